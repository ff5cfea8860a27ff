<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de">
<context>
    <name>ArduinoRobot</name>
    <message>
        <source>arduino: v=%1 m/s, w=%2 deg/s needs a wheel faster than max_wheel_mps=%3; both wheels scaled down</source>
        <translation>arduino: v=%1 m/s, w=%2 Grad/s erfordert ein Rad schneller als max_wheel_mps=%3; beide Räder herunterskaliert</translation>
    </message>
    <message>
        <source>no reply within %1 ms</source>
        <translation>keine Antwort innerhalb von %1 ms</translation>
    </message>
    <message>
        <source>unexpected reply '%1'</source>
        <translation>unerwartete Antwort '%1'</translation>
    </message>
    <message>
        <source>the firmware answered 'Invalid Command' (is it ros_arduino_bridge?)</source>
        <translation>die Firmware antwortete 'Invalid Command' (ist es ros_arduino_bridge?)</translation>
    </message>
</context>
<context>
    <name>Arguments</name>
    <message>
        <source>--%1: expected a number from %2 to %3, got '%4'</source>
        <translation>--%1: erwartet wird eine Zahl von %2 bis %3, erhalten: '%4'</translation>
    </message>
    <message>
        <source>--%1 is required</source>
        <translation>--%1 ist erforderlich</translation>
    </message>
    <message>
        <source>--%1: expected a whole number from %2 to %3, got '%4'</source>
        <translation>--%1: erwartet wird eine ganze Zahl von %2 bis %3, erhalten: '%4'</translation>
    </message>
    <message>
        <source>--%1: expected numbers from %2 to %3 separated by commas, got '%4'</source>
        <translation>--%1: erwartet werden durch Kommas getrennte Zahlen von %2 bis %3, erhalten: '%4'</translation>
    </message>
    <message>
        <source>the folder %1 does not exist</source>
        <translation>der Ordner %1 existiert nicht</translation>
    </message>
    <message>
        <source>%1 is not a folder</source>
        <translation>%1 ist kein Ordner</translation>
    </message>
    <message>
        <source>the folder %1 cannot be written</source>
        <translation>in den Ordner %1 kann nicht geschrieben werden</translation>
    </message>
    <message>
        <source>unexpected argument '%1'</source>
        <translation>unerwartetes Argument '%1'</translation>
    </message>
    <message>
        <source>--out: cannot create the folder %1</source>
        <translation>--out: der Ordner %1 kann nicht angelegt werden</translation>
    </message>
</context>
<context>
    <name>AtomicFile</name>
    <message>
        <source>%1: cannot be written: %2</source>
        <translation>%1: kann nicht geschrieben werden: %2</translation>
    </message>
</context>
<context>
    <name>BaselineParameters</name>
    <message>
        <source>%1: expected a number, got '%2'</source>
        <translation>%1: erwartet wird eine Zahl, erhalten: '%2'</translation>
    </message>
    <message>
        <source>unknown parameter '%1' (known: %2)</source>
        <translation>unbekannter Parameter '%1' (bekannt: %2)</translation>
    </message>
</context>
<context>
    <name>BenchCommand</name>
    <message>
        <source>ms per rendered camera frame at 320x240 and 640x480 along the route</source>
        <translation>ms pro gerendertem Kamerabild bei 320x240 und 640x480 entlang der Route</translation>
    </message>
    <message>
        <source>Time a part of Retrace on one thread (median and spread).</source>
        <translation>Einen Teil von Retrace auf einem Thread messen (Median und Streuung).</translation>
    </message>
    <message>
        <source>The world file or builtin:NAME (default: the benchmark's).</source>
        <translation>Die Weltdatei oder builtin:NAME (Vorgabe: die des Benchmarks).</translation>
    </message>
    <message>
        <source>give one benchmark: %1</source>
        <translation>einen Benchmark angeben: %1</translation>
    </message>
    <message>
        <source>unknown benchmark '%1'; the benchmarks are: %2</source>
        <translation>unbekannter Benchmark '%1'; verfügbar sind: %2</translation>
    </message>
    <message>
        <source>--world: %1</source>
        <translation>--world: %1</translation>
    </message>
    <message>
        <source>benchmark %1, world %2, one thread</source>
        <translation>Benchmark %1, Welt %2, ein Thread</translation>
    </message>
    <message>
        <source>configuration</source>
        <translation>Konfiguration</translation>
    </message>
    <message>
        <source>samples</source>
        <translation>Proben</translation>
    </message>
    <message>
        <source>median_ms</source>
        <translation>median_ms</translation>
    </message>
    <message>
        <source>p10_ms</source>
        <translation>p10_ms</translation>
    </message>
    <message>
        <source>p90_ms</source>
        <translation>p90_ms</translation>
    </message>
    <message>
        <source>mad_ms</source>
        <translation>mad_ms</translation>
    </message>
    <message>
        <source>max_ms</source>
        <translation>max_ms</translation>
    </message>
    <message>
        <source>cpu_median_ms</source>
        <translation>cpu_median_ms</translation>
    </message>
    <message>
        <source>setup_ms</source>
        <translation>setup_ms</translation>
    </message>
    <message>
        <source>ms per homing step (features, matching, geometry, decision) with SIFT and ORB at 320x240 and 640x480 along the route</source>
        <translation>ms pro Homing-Schritt (Merkmale, Matching, Geometrie, Entscheidung) mit SIFT und ORB bei 320x240 und 640x480 entlang der Route</translation>
    </message>
    <message>
        <source>--world: %1 has nothing to measure for benchmark %2 (it needs a route with a leg longer than 0.75 m)</source>
        <translation>--world: %1 bietet für Benchmark %2 nichts zu messen (er braucht eine Route mit einem Abschnitt länger als 0,75 m)</translation>
    </message>
    <message>
        <source>medians per sample:</source>
        <translation>Mediane pro Probe:</translation>
    </message>
    <message>
        <source>matches</source>
        <translation>Matches</translation>
    </message>
    <message>
        <source>inliers</source>
        <translation>Inlier</translation>
    </message>
    <message>
        <source>extract_cpu_ms</source>
        <translation>extract_cpu_ms</translation>
    </message>
    <message>
        <source>match_cpu_ms</source>
        <translation>match_cpu_ms</translation>
    </message>
    <message>
        <source>geometry_cpu_ms</source>
        <translation>geometry_cpu_ms</translation>
    </message>
    <message>
        <source>decide_cpu_ms</source>
        <translation>decide_cpu_ms</translation>
    </message>
    <message>
        <source>ms per 'route check' of a route of --waypoints waypoints (default 1000), without and with a feature cache; --frames checks each (default 5)</source>
        <translation>ms pro 'route check' einer Route mit --waypoints Wegpunkten (Vorgabe 1000), ohne und mit Merkmalscache; --frames Prüfungen je Fall (Vorgabe 5)</translation>
    </message>
    <message>
        <source>Number of timed samples per configuration (default 200; route-check: 5).</source>
        <translation>Anzahl gemessener Stichproben je Konfiguration (Vorgabe 200; route-check: 5).</translation>
    </message>
    <message>
        <source>Waypoints of the route (route-check; default 1000).</source>
        <translation>Wegpunkte der Route (route-check; Vorgabe 1000).</translation>
    </message>
</context>
<context>
    <name>BuiltinWorlds</name>
    <message>
        <source>Hall with a rectangular route</source>
        <translation>Halle mit einer rechteckigen Route</translation>
    </message>
    <message>
        <source>L-shaped hallway, 28 m</source>
        <translation>L-förmiger Flur, 28 m</translation>
    </message>
    <message>
        <source>L-shaped hallway with similarity, 35 m</source>
        <translation>L-förmiger Flur mit ähnlichen Abschnitten, 35 m</translation>
    </message>
    <message>
        <source>Arena for single-waypoint homing</source>
        <translation>Arena für das Homing zu einem Wegpunkt</translation>
    </message>
    <message>
        <source>Office with a U-shaped route between two desks</source>
        <translation>Büro mit einer U-förmigen Route zwischen zwei Schreibtischen</translation>
    </message>
</context>
<context>
    <name>CalibrateCommand</name>
    <message>
        <source>Calibrate a camera from chessboard images and write an OpenCV calibration file.</source>
        <translation>Eine Kamera anhand von Schachbrettbildern kalibrieren und eine OpenCV-Kalibrierdatei schreiben.</translation>
    </message>
    <message>
        <source>The chessboard images: a pattern such as 'DIR/left*.jpg' (quote it) or a folder.</source>
        <translation>Die Schachbrettbilder: ein Muster wie 'DIR/left*.jpg' (in Anführungszeichen) oder ein Ordner.</translation>
    </message>
    <message>
        <source>pattern</source>
        <translation>Muster</translation>
    </message>
    <message>
        <source>Inner corners of the board, COLUMNSxROWS (default 9x6).</source>
        <translation>Innere Ecken des Bretts, SPALTENxZEILEN (Vorgabe 9x6).</translation>
    </message>
    <message>
        <source>WxH</source>
        <translation>BxH</translation>
    </message>
    <message>
        <source>Side of one square in metres (default 0.025).</source>
        <translation>Seitenlänge eines Feldes in Metern (Vorgabe 0,025).</translation>
    </message>
    <message>
        <source>metres</source>
        <translation>Meter</translation>
    </message>
    <message>
        <source>Keep fx = fy (OpenCV's CALIB_FIX_ASPECT_RATIO).</source>
        <translation>fx = fy festhalten (CALIB_FIX_ASPECT_RATIO von OpenCV).</translation>
    </message>
    <message>
        <source>The calibration file to write (YAML).</source>
        <translation>Die zu schreibende Kalibrierdatei (YAML).</translation>
    </message>
    <message>
        <source>file</source>
        <translation>Datei</translation>
    </message>
    <message>
        <source>--images: no image matches '%1'</source>
        <translation>--images: kein Bild passt zu '%1'</translation>
    </message>
    <message>
        <source>board found in %1 of %2 images</source>
        <translation>Brett in %1 von %2 Bildern gefunden</translation>
    </message>
    <message>
        <source>  %1: no board</source>
        <translation>  %1: kein Brett</translation>
    </message>
    <message>
        <source>  %1: %2 px%3</source>
        <translation>  %1: %2 px%3</translation>
    </message>
    <message>
        <source>  (bad view: much worse than the others)</source>
        <translation>  (schlechte Ansicht: deutlich schlechter als die anderen)</translation>
    </message>
    <message>
        <source>image %1×%2, fx %3 px, fy %4 px, cx %5 px, cy %6 px</source>
        <translation>Bild %1×%2, fx %3 px, fy %4 px, cx %5 px, cy %6 px</translation>
    </message>
    <message>
        <source>distortion %1</source>
        <translation>Verzeichnung %1</translation>
    </message>
    <message>
        <source>RMS reprojection error %1 px</source>
        <translation>RMS-Rückprojektionsfehler %1 px</translation>
    </message>
    <message>
        <source>wrote %1</source>
        <translation>%1 geschrieben</translation>
    </message>
    <message>
        <source>warning: %1</source>
        <translation>Warnung: %1</translation>
    </message>
    <message>
        <source>--board: expected inner corners as COLUMNSxROWS, each from 3 to 100 (e.g. 9x6), got '%1'</source>
        <translation>--board: erwartet werden innere Ecken als SPALTENxZEILEN, jeweils von 3 bis 100 (z. B. 9x6), erhalten: '%1'</translation>
    </message>
</context>
<context>
    <name>CalibrationLauncher</name>
    <message>
        <source>Calibrate a camera</source>
        <translation>Eine Kamera kalibrieren</translation>
    </message>
    <message>
        <source>device:0, file:clip.avi or images:DIR</source>
        <translation>device:0, file:clip.avi oder images:DIR</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Camera:</source>
        <translation>Kamera:</translation>
    </message>
    <message>
        <source>Inner corners per row:</source>
        <translation>Innere Ecken pro Zeile:</translation>
    </message>
    <message>
        <source>Inner corners per column:</source>
        <translation>Innere Ecken pro Spalte:</translation>
    </message>
    <message>
        <source>Square size:</source>
        <translation>Feldgröße:</translation>
    </message>
    <message>
        <source>Choose a real camera: the simulator's camera is ideal already.</source>
        <translation>Eine echte Kamera wählen: die Kamera des Simulators ist bereits ideal.</translation>
    </message>
    <message>
        <source>The camera could not be opened: %1</source>
        <translation>Die Kamera ließ sich nicht öffnen: %1</translation>
    </message>
</context>
<context>
    <name>CalibrationQuality</name>
    <message>
        <source>Too few views: %1 (at least %2 are needed to trust the result).</source>
        <translation>Zu wenige Ansichten: %1 (mindestens %2 sind nötig, um dem Ergebnis zu trauen).</translation>
    </message>
    <message>
        <source>The views cover %1% of the image (at least %2% are needed): show the board near the edges and corners too.</source>
        <translation>Die Ansichten decken %1 % des Bildes ab (mindestens %2 % sind nötig): zeigen Sie das Brett auch nahe den Rändern und Ecken.</translation>
    </message>
    <message numerus="yes">
        <source>%n view(s) repeat an earlier one (almost the same corners): they add nothing.</source>
        <translation>
            <numerusform>%n Ansicht wiederholt eine frühere (fast dieselben Ecken): sie trägt nichts bei.</numerusform>
            <numerusform>%n Ansichten wiederholen eine frühere (fast dieselben Ecken): sie tragen nichts bei.</numerusform>
        </translation>
    </message>
    <message>
        <source>The views are too alike: the board's tilt differs by at most %1° between them (at least %2° are needed): tilt it more, to different sides.</source>
        <translation>Die Ansichten sind zu ähnlich: die Neigung des Bretts unterscheidet sich um höchstens %1° (mindestens %2° sind nötig): neigen Sie es stärker, zu verschiedenen Seiten.</translation>
    </message>
</context>
<context>
    <name>CameraFactory</name>
    <message>
        <source>%1: '%2' must be a positive number</source>
        <translation>%1: '%2' muss eine positive Zahl sein</translation>
    </message>
    <message>
        <source>%1: not a camera URI (expected %2:...)</source>
        <translation>%1: keine Kamera-URI (erwartet: %2:...)</translation>
    </message>
    <message>
        <source>%1: unknown option '%2'</source>
        <translation>%1: unbekannte Option '%2'</translation>
    </message>
    <message>
        <source>%1: the simulated camera needs a simulation</source>
        <translation>%1: die simulierte Kamera braucht eine Simulation</translation>
    </message>
    <message>
        <source>%1: names no %2</source>
        <translation>%1: %2 fehlt</translation>
    </message>
    <message>
        <source>device</source>
        <translation>Gerät</translation>
    </message>
    <message>
        <source>file or folder</source>
        <translation>Datei oder Ordner</translation>
    </message>
    <message>
        <source>%1: a device camera needs a clock</source>
        <translation>%1: eine Gerätekamera braucht eine Uhr</translation>
    </message>
    <message>
        <source>%1: unknown camera scheme '%2' (known: %3)</source>
        <translation>%1: unbekanntes Kameraschema '%2' (bekannt: %3)</translation>
    </message>
</context>
<context>
    <name>CameraFile</name>
    <message>
        <source>%1: no such file</source>
        <translation>%1: keine solche Datei</translation>
    </message>
    <message>
        <source>%1: not an OpenCV calibration file: %2</source>
        <translation>%1: keine OpenCV-Kalibrierdatei: %2</translation>
    </message>
    <message>
        <source>%1: the key 'camera_matrix' is missing</source>
        <translation>%1: der Schlüssel 'camera_matrix' fehlt</translation>
    </message>
    <message>
        <source>%1: 'camera_matrix' must be a 3×3 matrix</source>
        <translation>%1: 'camera_matrix' muss eine 3×3-Matrix sein</translation>
    </message>
    <message>
        <source>%1: 'camera_matrix' must have positive focal lengths fx and fy</source>
        <translation>%1: 'camera_matrix' muss positive Brennweiten fx und fy haben</translation>
    </message>
    <message>
        <source>%1: 'image_width' is missing or not a positive integer</source>
        <translation>%1: 'image_width' fehlt oder ist keine positive ganze Zahl</translation>
    </message>
    <message>
        <source>%1: 'image_height' is missing or not a positive integer</source>
        <translation>%1: 'image_height' fehlt oder ist keine positive ganze Zahl</translation>
    </message>
    <message>
        <source>%1: 'distortion_coefficients' must hold 4, 5, 8, 12 or 14 values</source>
        <translation>%1: 'distortion_coefficients' muss 4, 5, 8, 12 oder 14 Werte enthalten</translation>
    </message>
    <message>
        <source>%1: 'distortion_coefficients' are not finite</source>
        <translation>%1: 'distortion_coefficients' sind nicht endlich</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1: '%2' must be a number of degrees within ±%3</source>
        <translation>%1: '%2' muss eine Gradzahl innerhalb von ±%3 sein</translation>
    </message>
</context>
<context>
    <name>CameraMatch</name>
    <message>
        <source>the camera reports no image size</source>
        <translation>die Kamera meldet keine Bildgröße</translation>
    </message>
    <message>
        <source>the camera's images are %1×%2, the route '%3' was taught at %4×%5: the aspect ratios differ, so the images cannot be rescaled</source>
        <translation>die Bilder der Kamera sind %1×%2, die Route '%3' wurde mit %4×%5 eingelernt: die Seitenverhältnisse unterscheiden sich, daher lassen sich die Bilder nicht umskalieren</translation>
    </message>
    <message>
        <source>%1 %2 (route: %3)</source>
        <translation>%1 %2 (Route: %3)</translation>
    </message>
    <message>
        <source>use a camera at the route's resolution</source>
        <translation>eine Kamera mit der Auflösung der Route verwenden</translation>
    </message>
    <message>
        <source>use a camera at the route's resolution or allow rescaling with %1</source>
        <translation>eine Kamera mit der Auflösung der Route verwenden oder Umskalieren mit %1 erlauben</translation>
    </message>
    <message>
        <source>the camera's images are %1×%2, the route '%3' was taught at %4×%5; %6</source>
        <translation>die Bilder der Kamera sind %1×%2, die Route '%3' wurde mit %4×%5 eingelernt; %6</translation>
    </message>
    <message>
        <source>use the camera the route was taught with</source>
        <translation>die Kamera verwenden, mit der die Route eingelernt wurde</translation>
    </message>
    <message>
        <source>use the camera the route was taught with, or allow rescaling with %1</source>
        <translation>die Kamera verwenden, mit der die Route eingelernt wurde, oder Umskalieren mit %1 erlauben</translation>
    </message>
    <message>
        <source>the camera's calibration differs from the route '%1': %2; %3</source>
        <translation>die Kalibrierung der Kamera weicht von der Route '%1' ab: %2; %3</translation>
    </message>
</context>
<context>
    <name>CameraMountText</name>
    <message>
        <source>level (assumed)</source>
        <translation>waagerecht (angenommen)</translation>
    </message>
    <message>
        <source>assumed</source>
        <translation>angenommen</translation>
    </message>
    <message>
        <source>from the calibration file</source>
        <translation>aus der Kalibrierdatei</translation>
    </message>
    <message>
        <source>estimated from the teaching run, ±%1°</source>
        <translation>aus der Lernfahrt geschätzt, ±%1°</translation>
    </message>
    <message>
        <source>the simulated world's</source>
        <translation>die der simulierten Welt</translation>
    </message>
    <message>
        <source>pitch %1°, roll %2° (%3)</source>
        <translation>Neigung %1°, Rollwinkel %2° (%3)</translation>
    </message>
</context>
<context>
    <name>CameraWatchdog</name>
    <message>
        <source>%1: reopened</source>
        <translation>%1: wieder geöffnet</translation>
    </message>
    <message>
        <source>%1: reopening failed: %2</source>
        <translation>%1: erneutes Öffnen fehlgeschlagen: %2</translation>
    </message>
    <message>
        <source>camera %1 delivers again</source>
        <translation>Kamera %1 liefert wieder</translation>
    </message>
    <message>
        <source>camera %1 stopped delivering frames %2 s ago; reopening it</source>
        <translation>Kamera %1 liefert seit %2 s keine Bilder mehr; sie wird neu geöffnet</translation>
    </message>
</context>
<context>
    <name>ChessboardCalibration</name>
    <message>
        <source>%1: not an 8-bit grey or colour image</source>
        <translation>%1: kein 8-Bit-Grau- oder Farbbild</translation>
    </message>
    <message>
        <source>%1: %2×%3 pixels, but the first view has %4×%5</source>
        <translation>%1: %2×%3 Pixel, die erste Ansicht hat aber %4×%5</translation>
    </message>
    <message>
        <source>the board was found in %1 of %2 views; at least 3 are needed</source>
        <translation>das Brett wurde in %1 von %2 Ansichten gefunden; mindestens 3 sind nötig</translation>
    </message>
    <message>
        <source>the calibration failed: %1</source>
        <translation>die Kalibrierung ist fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>the calibration failed: the solution is not finite</source>
        <translation>die Kalibrierung ist fehlgeschlagen: die Lösung ist nicht endlich</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1: cannot be read as an image: %2</source>
        <translation>%1: kann nicht als Bild gelesen werden: %2</translation>
    </message>
</context>
<context>
    <name>Collision</name>
    <message>
        <source>wall %1</source>
        <translation>Wand %1</translation>
    </message>
    <message>
        <source>door %1</source>
        <translation>Tür %1</translation>
    </message>
    <message>
        <source>box %1</source>
        <translation>Kiste %1</translation>
    </message>
</context>
<context>
    <name>CommandLine</name>
    <message>
        <source>Show this help and exit.</source>
        <translation>Diese Hilfe anzeigen und beenden.</translation>
    </message>
    <message>
        <source>Show the version of Retrace and exit.</source>
        <translation>Die Version von Retrace anzeigen und beenden.</translation>
    </message>
    <message>
        <source>Print debug messages of every subsystem.</source>
        <translation>Debug-Meldungen aller Subsysteme ausgeben.</translation>
    </message>
    <message>
        <source>Print errors only, no progress or warnings.</source>
        <translation>Nur Fehler ausgeben, keinen Fortschritt und keine Warnungen.</translation>
    </message>
    <message>
        <source>Language of messages: en, de or zh_TW (default: the system's).</source>
        <translation>Sprache der Meldungen: en, de oder zh_TW (Vorgabe: die des Systems).</translation>
    </message>
    <message>
        <source>language</source>
        <translation>Sprache</translation>
    </message>
    <message>
        <source>Exit codes:
  0  success
  1  the task ran but failed (for example, navigation failed)
  2  usage error or bad input
</source>
        <translation>Exit-Codes:
  0  Erfolg
  1  die Aufgabe lief, schlug aber fehl (zum Beispiel die Navigation)
  2  falscher Aufruf oder ungültige Eingabe
</translation>
    </message>
    <message>
        <source>Subcommands:</source>
        <translation>Unterbefehle:</translation>
    </message>
    <message>
        <source>Show the help of a subcommand.</source>
        <translation>Die Hilfe eines Unterbefehls anzeigen.</translation>
    </message>
    <message>
        <source>Run 'retrace help SUBCOMMAND' for the options of one.</source>
        <translation>'retrace help UNTERBEFEHL' zeigt dessen Optionen.</translation>
    </message>
    <message>
        <source>Retrace: visual teach-and-replay navigation for mobile robots.
Without a subcommand, retrace opens the graphical application.</source>
        <translation>Retrace: visuelle Teach-and-Replay-Navigation für mobile Roboter.
Ohne Unterbefehl öffnet retrace die grafische Anwendung.</translation>
    </message>
    <message>
        <source>The subcommand to run (see below).</source>
        <translation>Der auszuführende Unterbefehl (siehe unten).</translation>
    </message>
    <message>
        <source>unknown subcommand '%1'; run 'retrace --help' for the list</source>
        <translation>unbekannter Unterbefehl '%1'; 'retrace --help' zeigt die Liste</translation>
    </message>
    <message>
        <source>failed in OpenCV (%1): %2</source>
        <translation>in OpenCV fehlgeschlagen (%1): %2</translation>
    </message>
    <message>
        <source>failed: out of memory</source>
        <translation>fehlgeschlagen: kein Speicher mehr frei</translation>
    </message>
    <message>
        <source>failed: %1</source>
        <translation>fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>failed: unknown exception</source>
        <translation>fehlgeschlagen: unbekannte Ausnahme</translation>
    </message>
</context>
<context>
    <name>Create2Robot</name>
    <message>
        <source>create2: v=%1 m/s, w=%2 deg/s needs a wheel faster than %3 mm/s; both wheels scaled down</source>
        <translation>create2: v=%1 m/s, w=%2 Grad/s erfordert ein Rad schneller als %3 mm/s; beide Räder herunterskaliert</translation>
    </message>
    <message>
        <source>create2: both wheels dropped</source>
        <translation>create2: beide Räder abgesenkt</translation>
    </message>
    <message>
        <source>create2: left wheel dropped</source>
        <translation>create2: linkes Rad abgesenkt</translation>
    </message>
    <message>
        <source>create2: right wheel dropped</source>
        <translation>create2: rechtes Rad abgesenkt</translation>
    </message>
    <message>
        <source>create2: front bumper pressed</source>
        <translation>create2: vorderer Stoßfänger gedrückt</translation>
    </message>
    <message>
        <source>create2: left bumper pressed</source>
        <translation>create2: linker Stoßfänger gedrückt</translation>
    </message>
    <message>
        <source>create2: right bumper pressed</source>
        <translation>create2: rechter Stoßfänger gedrückt</translation>
    </message>
    <message>
        <source>create2: the robot left Safe mode (OI mode %1: cliff, wheel drop or charger)</source>
        <translation>create2: der Roboter hat den Safe-Modus verlassen (OI-Modus %1: Absturzkante, Radabsenkung oder Ladestation)</translation>
    </message>
    <message>
        <source>create2: the robot does not enter Safe mode (OI mode %1)</source>
        <translation>create2: der Roboter wechselt nicht in den Safe-Modus (OI-Modus %1)</translation>
    </message>
</context>
<context>
    <name>Dataset</name>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1:1: the header must be '%2'</source>
        <translation>%1:1: die Kopfzeile muss '%2' lauten</translation>
    </message>
    <message>
        <source>%1:%2: %3</source>
        <translation>%1:%2: %3</translation>
    </message>
    <message>
        <source>expected %1 values, got %2</source>
        <translation>erwartet werden %1 Werte, erhalten: %2</translation>
    </message>
    <message>
        <source>value %1 '%2' is not a number</source>
        <translation>Wert %1 '%2' ist keine Zahl</translation>
    </message>
    <message>
        <source>the time goes backwards</source>
        <translation>die Zeit läuft rückwärts</translation>
    </message>
    <message>
        <source>%1: no frame %2</source>
        <translation>%1: kein Bild %2</translation>
    </message>
    <message>
        <source>%1: no such folder</source>
        <translation>%1: kein solcher Ordner</translation>
    </message>
    <message>
        <source>expected seq,t_s,file</source>
        <translation>erwartet wird seq,t_s,file</translation>
    </message>
    <message>
        <source>seq and t_s must be numbers</source>
        <translation>seq und t_s müssen Zahlen sein</translation>
    </message>
    <message>
        <source>'%1' is not a file name in images/</source>
        <translation>'%1' ist kein Dateiname in images/</translation>
    </message>
    <message>
        <source>frames must be in order of time and sequence number</source>
        <translation>Bilder müssen nach Zeit und Sequenznummer geordnet sein</translation>
    </message>
</context>
<context>
    <name>DatasetJson</name>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>'format' must be "%1"</source>
        <translation>'format' muss "%1" sein</translation>
    </message>
    <message>
        <source>'version' %1 is not supported (expected %2)</source>
        <translation>'version' %1 wird nicht unterstützt (erwartet: %2)</translation>
    </message>
    <message>
        <source>'camera.%1' is missing or not a number</source>
        <translation>'camera.%1' fehlt oder ist keine Zahl</translation>
    </message>
    <message>
        <source>'camera' must have a positive size</source>
        <translation>'camera' muss eine positive Größe haben</translation>
    </message>
    <message>
        <source>not JSON: %1 at byte %2</source>
        <translation>kein JSON: %1 bei Byte %2</translation>
    </message>
    <message>
        <source>'camera.mount' needs the numbers pitch_deg and roll_deg</source>
        <translation>'camera.mount' braucht die Zahlen pitch_deg und roll_deg</translation>
    </message>
    <message>
        <source>'camera.mount.source' '%1' is unknown (use assumed, calibration, estimated or world)</source>
        <translation>'camera.mount.source' '%1' ist unbekannt (assumed, calibration, estimated oder world verwenden)</translation>
    </message>
</context>
<context>
    <name>DatasetRecorder</name>
    <message>
        <source>%1: the recorder is already recording</source>
        <translation>%1: der Rekorder zeichnet bereits auf</translation>
    </message>
    <message>
        <source>%1: already holds a dataset; choose an empty folder</source>
        <translation>%1: enthält bereits einen Datensatz; einen leeren Ordner wählen</translation>
    </message>
    <message>
        <source>%1: cannot create the folder</source>
        <translation>%1: der Ordner kann nicht angelegt werden</translation>
    </message>
    <message>
        <source>%1: cannot be written: %2</source>
        <translation>%1: kann nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <source>%1: writing failed (%2); the recording stopped</source>
        <translation>%1: Schreiben fehlgeschlagen (%2); die Aufzeichnung wurde beendet</translation>
    </message>
    <message>
        <source>%1: the recording reached its limit of %2 bytes (as on a full disk); it stopped after %3 frames</source>
        <translation>%1: die Aufzeichnung hat ihre Grenze von %2 Byte erreicht (wie bei voller Festplatte); sie endete nach %3 Bildern</translation>
    </message>
    <message>
        <source>%1: writing failed (%2); the recording stopped after %3 frames</source>
        <translation>%1: Schreiben fehlgeschlagen (%2); die Aufzeichnung endete nach %3 Bildern</translation>
    </message>
    <message>
        <source>%1: frame %2 cannot be encoded: %3</source>
        <translation>%1: Bild %2 kann nicht kodiert werden: %3</translation>
    </message>
    <message>
        <source>%1: cannot be written (%2); the recording stopped</source>
        <translation>%1: kann nicht geschrieben werden (%2); die Aufzeichnung wurde beendet</translation>
    </message>
    <message>
        <source>%1; the recording stopped</source>
        <translation>%1; die Aufzeichnung wurde beendet</translation>
    </message>
    <message>
        <source>%1: writing failed (%2)</source>
        <translation>%1: Schreiben fehlgeschlagen (%2)</translation>
    </message>
    <message>
        <source>%1; the recording is incomplete</source>
        <translation>%1; die Aufzeichnung ist unvollständig</translation>
    </message>
</context>
<context>
    <name>DeviceCamera</name>
    <message>
        <source>camera %1: %2</source>
        <translation>Kamera %1: %2</translation>
    </message>
    <message>
        <source>camera %1: cannot be opened (no such V4L2 device, or busy)</source>
        <translation>Kamera %1: kann nicht geöffnet werden (kein solches V4L2-Gerät oder belegt)</translation>
    </message>
    <message>
        <source>camera %1: asked %2×%3 at %4 fps, granted %5×%6 at %7 fps</source>
        <translation>Kamera %1: angefragt %2×%3 bei %4 fps, erhalten %5×%6 bei %7 fps</translation>
    </message>
</context>
<context>
    <name>DriveCommand</name>
    <message>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <source>collision</source>
        <translation>Kollision</translation>
    </message>
    <message>
        <source>wheel drop</source>
        <translation>Rad abgesenkt</translation>
    </message>
    <message>
        <source>stall</source>
        <translation>blockiert</translation>
    </message>
    <message>
        <source>link lost</source>
        <translation>Verbindung verloren</translation>
    </message>
    <message>
        <source>mode lost</source>
        <translation>Modus verloren</translation>
    </message>
    <message>
        <source>Drive a robot at a constant speed for a few seconds and print its odometry (a smoke test of the link).</source>
        <translation>Einen Roboter einige Sekunden mit konstanter Geschwindigkeit fahren und seine Odometrie ausgeben (ein Schnelltest der Verbindung).</translation>
    </message>
    <message>
        <source>The robot URI, e.g. create2:/dev/ttyUSB0, kobuki:/dev/ttyUSB0 or arduino:/dev/ttyACM0?ticks_per_m=1000&amp;base_m=0.3.</source>
        <translation>Die Roboter-URI, z. B. create2:/dev/ttyUSB0, kobuki:/dev/ttyUSB0 oder arduino:/dev/ttyACM0?ticks_per_m=1000&amp;base_m=0.3.</translation>
    </message>
    <message>
        <source>Forward speed, m/s (default 0.1).</source>
        <translation>Vorwärtsgeschwindigkeit, m/s (Vorgabe 0,1).</translation>
    </message>
    <message>
        <source>Turn rate, degrees/s, &gt; 0 turns right (default 0).</source>
        <translation>Drehrate, Grad/s, &gt; 0 dreht nach rechts (Vorgabe 0).</translation>
    </message>
    <message>
        <source>How long to drive, s (default 2).</source>
        <translation>Fahrdauer, s (Vorgabe 2).</translation>
    </message>
    <message>
        <source>fault: %1: %2</source>
        <translation>Fehler: %1: %2</translation>
    </message>
    <message>
        <source>limit: %1</source>
        <translation>Begrenzung: %1</translation>
    </message>
    <message>
        <source>the robot on %1 does not answer</source>
        <translation>der Roboter an %1 antwortet nicht</translation>
    </message>
    <message>
        <source>interrupted by %1: stopping</source>
        <translation>unterbrochen durch %1: wird angehalten</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>angehalten</translation>
    </message>
    <message>
        <source>t=%1 s x=%2 m z=%3 m heading=%4 deg v=%5 m/s w=%6 deg/s</source>
        <translation>t=%1 s x=%2 m z=%3 m Richtung=%4 Grad v=%5 m/s w=%6 Grad/s</translation>
    </message>
    <message>
        <source>the stop could not be sent: the link to %1 is down; the robot may still be moving</source>
        <translation>der Halt konnte nicht gesendet werden: die Verbindung zu %1 ist unterbrochen; der Roboter fährt vielleicht noch</translation>
    </message>
</context>
<context>
    <name>Elide</name>
    <message>
        <source>%1… (%2 characters)</source>
        <translation>%1… (%2 Zeichen)</translation>
    </message>
</context>
<context>
    <name>EmulateCommand</name>
    <message>
        <source>Run a robot's firmware emulator on a pseudo-terminal and print its path.</source>
        <translation>Den Firmware-Emulator eines Roboters auf einem Pseudoterminal starten und dessen Pfad ausgeben.</translation>
    </message>
    <message>
        <source>create2, kobuki or arduino.</source>
        <translation>create2, kobuki oder arduino.</translation>
    </message>
    <message>
        <source>Start at this world's route start (FILE or builtin:NAME).</source>
        <translation>Am Routenstart dieser Welt beginnen (DATEI oder builtin:NAME).</translation>
    </message>
    <message>
        <source>Also make this symlink to the pty, a path that stays the same.</source>
        <translation>Zusätzlich diesen symbolischen Link auf das Pty anlegen, ein gleichbleibender Pfad.</translation>
    </message>
    <message>
        <source>Start with faults switched on: a comma-separated list of silence, garbage, bad-checksum, bump, wheel-drop, noise, truncated, header-only, oversized-length, flood, encoder-jump.</source>
        <translation>Mit eingeschalteten Fehlern starten: eine durch Kommas getrennte Liste aus silence, garbage, bad-checksum, bump, wheel-drop, noise, truncated, header-only, oversized-length, flood, encoder-jump.</translation>
    </message>
    <message>
        <source>give one protocol: create2, kobuki or arduino</source>
        <translation>ein Protokoll angeben: create2, kobuki oder arduino</translation>
    </message>
    <message>
        <source>unknown protocol '%1' (known: create2, kobuki, arduino)</source>
        <translation>unbekanntes Protokoll '%1' (bekannt: create2, kobuki, arduino)</translation>
    </message>
    <message>
        <source>--fault: unknown fault '%1' (known: %2)</source>
        <translation>--fault: unbekannter Fehler '%1' (bekannt: %2)</translation>
    </message>
    <message>
        <source>try: retrace drive --robot %1:%2</source>
        <translation>Versuch: retrace drive --robot %1:%2</translation>
    </message>
    <message>
        <source>truth: x=%1 m z=%2 m heading=%3 deg</source>
        <translation>Ground Truth: x=%1 m z=%2 m Richtung=%3 Grad</translation>
    </message>
    <message>
        <source>--link: %1 exists and is not a symlink; it is not replaced</source>
        <translation>--link: %1 existiert und ist kein symbolischer Link; es wird nicht ersetzt</translation>
    </message>
</context>
<context>
    <name>ExperimentCommand</name>
    <message>
        <source>Folder for NAME.json, NAME.md and the plots.</source>
        <translation>Ordner für NAME.json, NAME.md und die Diagramme.</translation>
    </message>
    <message>
        <source>dir</source>
        <translation>ordner</translation>
    </message>
    <message>
        <source>Trials (table2: 30, table3: 3 per cell, table1: 1 per world, fig6: landmark sets, 1).</source>
        <translation>Durchläufe (table2: 30, table3: 3 pro Zelle, table1: 1 pro Welt, fig6: Landmarkensätze, 1).</translation>
    </message>
    <message>
        <source>n</source>
        <translation>n</translation>
    </message>
    <message>
        <source>Seed of the whole run (default 1).</source>
        <translation>Startwert des gesamten Laufs (Vorgabe 1).</translation>
    </message>
    <message>
        <source>Trials run in parallel (default: all cores).</source>
        <translation>Parallel laufende Durchläufe (Vorgabe: alle Kerne).</translation>
    </message>
    <message>
        <source>table3: comma-separated replay speeds in m/s (default 0.04,0.08,0.1,0.2,0.5,1).</source>
        <translation>table3: durch Kommas getrennte Wiedergabegeschwindigkeiten in m/s (Vorgabe 0.04,0.08,0.1,0.2,0.5,1).</translation>
    </message>
    <message>
        <source>list</source>
        <translation>list</translation>
    </message>
    <message>
        <source>expected one experiment name (%1)</source>
        <translation>erwartet wird ein Experimentname (%1)</translation>
    </message>
    <message>
        <source>unknown experiment '%1' (known: %2)</source>
        <translation>unbekanntes Experiment '%1' (bekannt: %2)</translation>
    </message>
    <message>
        <source>%1 done in %2 s with %3 jobs; wrote %4</source>
        <translation>%1 fertig in %2 s mit %3 Jobs; %4 geschrieben</translation>
    </message>
    <message>
        <source>Rerun one of the paper's experiments (table1, table2, table3, fig6) in the simulator, or homing in generated worlds (unseen).</source>
        <translation>Eines der Experimente des Artikels (table1, table2, table3, fig6) im Simulator wiederholen, oder Homing in generierten Welten (unseen).</translation>
    </message>
    <message>
        <source>table1, table2, table3, fig6 or unseen.</source>
        <translation>table1, table2, table3, fig6 oder unseen.</translation>
    </message>
    <message>
        <source>unseen: generated worlds (default 50).</source>
        <translation>unseen: generierte Welten (Standard 50).</translation>
    </message>
    <message>
        <source>--worlds is for the unseen experiment</source>
        <translation>--worlds gilt nur für das Experiment unseen</translation>
    </message>
</context>
<context>
    <name>Experiments</name>
    <message>
        <source>multi-waypoint replays of hall-rectangle, hallway-l28, hallway-l35-similar</source>
        <translation>Wiedergaben über mehrere Wegpunkte in hall-rectangle, hallway-l28, hallway-l35-similar</translation>
    </message>
    <message>
        <source>single-waypoint homing in homing-arena: mvh, evh, mvh-disp (30 trials)</source>
        <translation>Homing zu einem Wegpunkt in homing-arena: mvh, evh, mvh-disp (30 Durchläufe)</translation>
    </message>
    <message>
        <source>office-u at 4-100 cm/s: mvh against qvn (3 trials per cell)</source>
        <translation>office-u bei 4–100 cm/s: mvh gegen qvn (3 Durchläufe pro Zelle)</translation>
    </message>
    <message>
        <source>the mean |v - v'| field around a waypoint (pure geometry)</source>
        <translation>das Feld des mittleren |v - v'| um einen Wegpunkt (reine Geometrie)</translation>
    </message>
    <message>
        <source>generated buildings, taught and replayed, also under changed conditions</source>
        <translation>generierte Gebäude, eingelernt und wiedergegeben, auch unter veränderten Bedingungen</translation>
    </message>
</context>
<context>
    <name>FeatureCache</name>
    <message>
        <source>it leads outside the route folder, to %1</source>
        <translation>sie führt aus dem Routenordner hinaus, nach %1</translation>
    </message>
    <message>
        <source>not a feature cache file of version %1</source>
        <translation>keine Merkmalscache-Datei der Version %1</translation>
    </message>
    <message>
        <source>the keypoints and descriptors do not match keypoint_count</source>
        <translation>die Keypoints und Deskriptoren passen nicht zu keypoint_count</translation>
    </message>
</context>
<context>
    <name>Fig6</name>
    <message>
        <source>Pure geometry: the paper's camera (320×240, fx = %1 px, 0.45 m above the floor), %2 random landmarks inside the waypoint's field of view 6–12 m ahead, %3 landmark set(s), the robot with the waypoint's heading at every point of a 10 m × 10 m grid in 10 cm steps.</source>
        <translation>Reine Geometrie: die Kamera des Artikels (320×240, fx = %1 px, 0,45 m über dem Boden), %2 zufällige Landmarken im Sichtfeld des Wegpunkts 6–12 m voraus, %3 Landmarkensatz/-sätze, der Roboter mit der Richtung des Wegpunkts an jedem Punkt eines Rasters von 10 m × 10 m in Schritten von 10 cm.</translation>
    </message>
    <message>
        <source>Files: fig6.csv (the field), fig6-field.png (heat map), fig6-cuts.png (the cuts, the 4 px arrival threshold dashed).</source>
        <translation>Dateien: fig6.csv (das Feld), fig6-field.png (Heatmap), fig6-cuts.png (die Schnitte, die Ankunftsschwelle von 4 px gestrichelt).</translation>
    </message>
</context>
<context>
    <name>FileStorageText</name>
    <message>
        <source>nested too deeply: more than %1 levels by line %2</source>
        <translation>zu tief verschachtelt: mehr als %1 Ebenen bis Zeile %2</translation>
    </message>
    <message>
        <source>holds more than %1 opening brackets or XML elements (by line %2)</source>
        <translation>enthält mehr als %1 öffnende Klammern oder XML-Elemente (bis Zeile %2)</translation>
    </message>
    <message>
        <source>cannot be decompressed (zlib cannot start)</source>
        <translation>kann nicht entpackt werden (zlib kann nicht starten)</translation>
    </message>
    <message>
        <source>decompresses to more than %1 bytes</source>
        <translation>ergibt entpackt mehr als %1 Byte</translation>
    </message>
    <message>
        <source>is damaged gzip data (%1)</source>
        <translation>enthält beschädigte gzip-Daten (%1)</translation>
    </message>
    <message>
        <source>cut short</source>
        <translation>vorzeitig abgeschnitten</translation>
    </message>
    <message>
        <source>is too large (%1 bytes; at most %2)</source>
        <translation>ist zu groß (%1 Byte; höchstens %2)</translation>
    </message>
    <message>
        <source>OpenCV cannot parse it as YAML, XML or JSON</source>
        <translation>OpenCV kann sie nicht als YAML, XML oder JSON verarbeiten</translation>
    </message>
    <message>
        <source>OpenCV cannot parse it as YAML, XML or JSON (%1)</source>
        <translation>OpenCV kann sie nicht als YAML, XML oder JSON verarbeiten (%1)</translation>
    </message>
</context>
<context>
    <name>FileSystem</name>
    <message>
        <source>it already exists</source>
        <translation>existiert bereits</translation>
    </message>
    <message>
        <source>the destination already exists</source>
        <translation>das Ziel existiert bereits</translation>
    </message>
</context>
<context>
    <name>FirmwareEmulator</name>
    <message>
        <source>openpty failed: %1</source>
        <translation>openpty fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>cannot make the link %1 to %2</source>
        <translation>der Link %1 auf %2 kann nicht angelegt werden</translation>
    </message>
    <message>
        <source>cannot make the link %1: something that is not a symlink is in the way</source>
        <translation>der Link %1 kann nicht angelegt werden: dort liegt etwas, das kein symbolischer Link ist</translation>
    </message>
</context>
<context>
    <name>GamepadMapping</name>
    <message>
        <source>Left stick, left/right</source>
        <translation>Linker Stick, links/rechts</translation>
    </message>
    <message>
        <source>Left stick, up/down</source>
        <translation>Linker Stick, hoch/runter</translation>
    </message>
    <message>
        <source>Right stick, left/right</source>
        <translation>Rechter Stick, links/rechts</translation>
    </message>
    <message>
        <source>Right stick, up/down</source>
        <translation>Rechter Stick, hoch/runter</translation>
    </message>
    <message>
        <source>Left trigger</source>
        <translation>Linker Trigger</translation>
    </message>
    <message>
        <source>Right trigger</source>
        <translation>Rechter Trigger</translation>
    </message>
</context>
<context>
    <name>GuiCommand</name>
    <message>
        <source>Open the operator's application (the default without a subcommand).</source>
        <translation>Die Bedieneranwendung öffnen (Vorgabe ohne Unterbefehl).</translation>
    </message>
    <message>
        <source>Simulated world: builtin:NAME or a world file.</source>
        <translation>Simulierte Welt: builtin:NAME oder eine Weltdatei.</translation>
    </message>
    <message>
        <source>world</source>
        <translation>Welt</translation>
    </message>
    <message>
        <source>Route folder to open (NAME.retrace).</source>
        <translation>Zu öffnender Routenordner (NAME.retrace).</translation>
    </message>
    <message>
        <source>folder</source>
        <translation>ordner</translation>
    </message>
    <message>
        <source>Robot URI (default sim:).</source>
        <translation>Roboter-URI (Vorgabe sim:).</translation>
    </message>
    <message>
        <source>uri</source>
        <translation>uri</translation>
    </message>
    <message>
        <source>Camera URI (default sim:).</source>
        <translation>Kamera-URI (Vorgabe sim:).</translation>
    </message>
    <message>
        <source>Save each mode as PNG into this folder (teach, route, replay, map), then exit.</source>
        <translation>Jeden Modus als PNG in diesem Ordner speichern (teach, route, replay, map) und dann beenden.</translation>
    </message>
    <message>
        <source>Start the replay at once, print its summary and the GUI's worst event-loop stall when it ends, then exit (1 if it failed).</source>
        <translation>Die Wiedergabe sofort starten, an ihrem Ende die Zusammenfassung und den längsten Stillstand der GUI-Ereignisschleife ausgeben, dann beenden (1, wenn sie fehlschlug).</translation>
    </message>
    <message>
        <source>With --replay-and-quit: press Stop after this many wall-clock seconds (0: never).</source>
        <translation>Mit --replay-and-quit: nach so vielen Sekunden Echtzeit Stopp drücken (0: nie).</translation>
    </message>
    <message>
        <source>seconds</source>
        <translation>sekunden</translation>
    </message>
    <message>
        <source>Simulated seconds per wall second (default 1; 0: as fast as possible).</source>
        <translation>Simulierte Sekunden pro Echtzeitsekunde (Vorgabe 1; 0: so schnell wie möglich).</translation>
    </message>
    <message>
        <source>rate</source>
        <translation>rate</translation>
    </message>
    <message>
        <source>success</source>
        <translation>Erfolg</translation>
    </message>
    <message>
        <source>failed: %1</source>
        <translation>fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>duration %1 s, distance %2 m</source>
        <translation>Dauer %1 s, Strecke %2 m</translation>
    </message>
    <message>
        <source>worst GUI event-loop stall: %1 ms (%2 over 50 ms in %3 ticks)</source>
        <translation>längster Stillstand der GUI-Ereignisschleife: %1 ms (%2 über 50 ms in %3 Takten)</translation>
    </message>
    <message>
        <source>wrote %1</source>
        <translation>%1 geschrieben</translation>
    </message>
    <message>
        <source>retrace gui: %1: stopping the robot and quitting</source>
        <translation>retrace gui: %1: der Roboter wird angehalten und das Programm beendet</translation>
    </message>
    <message>
        <source>With --replay-and-quit: the replay method (mvh, mvh-disp, evh or qvn; default: the Replay mode's choice).</source>
        <translation>Mit --replay-and-quit: das Verfahren der Wiederholung (mvh, mvh-disp, evh oder qvn; Vorgabe: die Wahl im Wiederholen-Modus).</translation>
    </message>
    <message>
        <source>method</source>
        <translation>Methode</translation>
    </message>
    <message>
        <source>With --replay-and-quit: the folder for report.json and telemetry.csv (default: a new folder beside the route).</source>
        <translation>Mit --replay-and-quit: der Ordner für report.json und telemetry.csv (Vorgabe: ein neuer Ordner neben der Route).</translation>
    </message>
    <message>
        <source>dir</source>
        <translation>ordner</translation>
    </message>
    <message>
        <source>--%1 goes with --replay-and-quit</source>
        <translation>--%1 gehört zu --replay-and-quit</translation>
    </message>
    <message>
        <source>--method: expected one of %1, got '%2'</source>
        <translation>--method: erwartet wird eines von %1, erhalten: '%2'</translation>
    </message>
</context>
<context>
    <name>ImageDecoder</name>
    <message>
        <source>the JPEG file is truncated (it ends before its end-of-image marker)</source>
        <translation>die JPEG-Datei ist abgeschnitten (sie endet vor ihrer End-of-Image-Markierung)</translation>
    </message>
    <message>
        <source>not a readable image (%1 bytes; not a PNG, JPEG, BMP, TIFF, WebP, PNM or Sun raster file)</source>
        <translation>kein lesbares Bild (%1 Byte; keine PNG-, JPEG-, BMP-, TIFF-, WebP-, PNM- oder Sun-Raster-Datei)</translation>
    </message>
    <message>
        <source>not a readable image (its %1 header gives a size of %2×%3)</source>
        <translation>kein lesbares Bild (sein %1-Header gibt eine Größe von %2×%3 an)</translation>
    </message>
    <message>
        <source>the %1 image of %2×%3 pixels is too large (at most %4 pixels wide and high and %5 megapixels)</source>
        <translation>das %1-Bild mit %2×%3 Pixeln ist zu groß (höchstens %4 Pixel breit und hoch und %5 Megapixel)</translation>
    </message>
    <message>
        <source>not a readable image (%1 bytes; a damaged %2 file)</source>
        <translation>kein lesbares Bild (%1 Byte; eine beschädigte %2-Datei)</translation>
    </message>
</context>
<context>
    <name>ImageFile</name>
    <message>
        <source>%1: the image could not be encoded as PNG</source>
        <translation>%1: das Bild konnte nicht als PNG kodiert werden</translation>
    </message>
    <message>
        <source>%1: no such file</source>
        <translation>%1: keine solche Datei</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
</context>
<context>
    <name>ImageSequenceCamera</name>
    <message>
        <source>%1: no such folder</source>
        <translation>%1: kein solcher Ordner</translation>
    </message>
    <message>
        <source>%1: the folder holds no images</source>
        <translation>%1: der Ordner enthält keine Bilder</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1:%2: expected 'NAME T_S' or 'T_S'</source>
        <translation>%1:%2: erwartet wird 'NAME T_S' oder 'T_S'</translation>
    </message>
    <message>
        <source>%1:%2: more times than the %3 images</source>
        <translation>%1:%2: mehr Zeiten als die %3 Bilder</translation>
    </message>
    <message>
        <source>%1:%2: names '%3', but image %4 is '%5'</source>
        <translation>%1:%2: nennt '%3', aber Bild %4 ist '%5'</translation>
    </message>
    <message>
        <source>%1:%2: the time %3 s does not increase</source>
        <translation>%1:%2: die Zeit %3 s nimmt nicht zu</translation>
    </message>
    <message>
        <source>%1: %2 times for %3 images</source>
        <translation>%1: %2 Zeiten für %3 Bilder</translation>
    </message>
    <message>
        <source>%1: not a readable 8-bit grey or colour image; skipped</source>
        <translation>%1: kein lesbares 8-Bit-Grau- oder Farbbild; übersprungen</translation>
    </message>
    <message>
        <source>%1: %2; skipped</source>
        <translation>%1: %2; übersprungen</translation>
    </message>
</context>
<context>
    <name>InputFile</name>
    <message>
        <source>does not exist</source>
        <translation>existiert nicht</translation>
    </message>
    <message>
        <source>does not exist (a part of its path is not a folder)</source>
        <translation>existiert nicht (ein Teil des Pfads ist kein Ordner)</translation>
    </message>
    <message>
        <source>cannot be read: permission denied</source>
        <translation>kann nicht gelesen werden: Zugriff verweigert</translation>
    </message>
    <message>
        <source>cannot be read: too many levels of symbolic links</source>
        <translation>kann nicht gelesen werden: zu viele Ebenen symbolischer Links</translation>
    </message>
    <message>
        <source>cannot be read: %1</source>
        <translation>kann nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>is a FIFO (named pipe), not a regular file</source>
        <translation>ist ein FIFO (Named Pipe), keine reguläre Datei</translation>
    </message>
    <message>
        <source>is a folder, not a regular file</source>
        <translation>ist ein Ordner, keine reguläre Datei</translation>
    </message>
    <message>
        <source>is a device, not a regular file</source>
        <translation>ist ein Gerät, keine reguläre Datei</translation>
    </message>
    <message>
        <source>is a socket, not a regular file</source>
        <translation>ist ein Socket, keine reguläre Datei</translation>
    </message>
    <message>
        <source>is not a regular file</source>
        <translation>ist keine reguläre Datei</translation>
    </message>
    <message>
        <source>is too large (%1 bytes; at most %2)</source>
        <translation>ist zu groß (%1 Byte; höchstens %2)</translation>
    </message>
    <message>
        <source>does not exist (the path is empty)</source>
        <translation>existiert nicht (der Pfad ist leer)</translation>
    </message>
</context>
<context>
    <name>JsonFieldReader</name>
    <message>
        <source>null</source>
        <translation>null</translation>
    </message>
    <message>
        <source>a boolean (%1)</source>
        <translation>ein Wahrheitswert (%1)</translation>
    </message>
    <message>
        <source>a number (%1)</source>
        <translation>eine Zahl (%1)</translation>
    </message>
    <message>
        <source>a string ("%1")</source>
        <translation>eine Zeichenkette ("%1")</translation>
    </message>
    <message>
        <source>an array</source>
        <translation>ein Array</translation>
    </message>
    <message>
        <source>an object</source>
        <translation>ein Objekt</translation>
    </message>
    <message>
        <source>nothing</source>
        <translation>nichts</translation>
    </message>
    <message>
        <source>expected a number, got %1</source>
        <translation>erwartet wird eine Zahl, erhalten: %1</translation>
    </message>
    <message>
        <source>expected a finite number</source>
        <translation>erwartet wird eine endliche Zahl</translation>
    </message>
    <message>
        <source>must be at most %1, got %2</source>
        <translation>darf höchstens %1 sein, erhalten: %2</translation>
    </message>
    <message>
        <source>must be positive, got %1</source>
        <translation>muss positiv sein, erhalten: %1</translation>
    </message>
    <message>
        <source>must not be negative, got %1</source>
        <translation>darf nicht negativ sein, erhalten: %1</translation>
    </message>
    <message>
        <source>must be between %1 and %2, got %3</source>
        <translation>muss zwischen %1 und %2 liegen, erhalten: %3</translation>
    </message>
    <message>
        <source>must be greater than %1 and less than %2, got %3</source>
        <translation>muss größer als %1 und kleiner als %2 sein, erhalten: %3</translation>
    </message>
    <message>
        <source>expected a whole number, got %1</source>
        <translation>erwartet wird eine ganze Zahl, erhalten: %1</translation>
    </message>
    <message>
        <source>expected a string, got %1</source>
        <translation>erwartet wird eine Zeichenkette, erhalten: %1</translation>
    </message>
    <message>
        <source>expected true or false, got %1</source>
        <translation>erwartet wird true oder false, erhalten: %1</translation>
    </message>
    <message>
        <source>expected an array of %1 numbers</source>
        <translation>erwartet wird ein Array aus %1 Zahlen</translation>
    </message>
    <message>
        <source>expected an array, got %1</source>
        <translation>erwartet wird ein Array, erhalten: %1</translation>
    </message>
    <message>
        <source>unknown key (allowed here: %1)</source>
        <translation>unbekannter Schlüssel (hier erlaubt: %1)</translation>
    </message>
    <message>
        <source>expected an object, got %1</source>
        <translation>erwartet wird ein Objekt, erhalten: %1</translation>
    </message>
    <message>
        <source>required key is missing</source>
        <translation>erforderlicher Schlüssel fehlt</translation>
    </message>
    <message>
        <source>not valid JSON at line %1, column %2 (byte %3 of %4): %5</source>
        <translation>kein gültiges JSON in Zeile %1, Spalte %2 (Byte %3 von %4): %5</translation>
    </message>
    <message>
        <source>expected a JSON object at the top level</source>
        <translation>erwartet wird ein JSON-Objekt auf oberster Ebene</translation>
    </message>
    <message>
        <source>required key is missing; the file should start with "format": "%1"</source>
        <translation>erforderlicher Schlüssel fehlt; die Datei sollte mit "format": "%1" beginnen</translation>
    </message>
    <message>
        <source>expected "%1", got "%2"</source>
        <translation>erwartet wird "%1", erhalten: "%2"</translation>
    </message>
    <message>
        <source>version %1 is not supported; this build reads version %2</source>
        <translation>Version %1 wird nicht unterstützt; dieser Build liest Version %2</translation>
    </message>
</context>
<context>
    <name>KobukiRobot</name>
    <message>
        <source>kobuki: v=%1 m/s, w=%2 deg/s needs a wheel faster than %3 mm/s; both wheels scaled down</source>
        <translation>kobuki: v=%1 m/s, w=%2 Grad/s erfordert ein Rad schneller als %3 mm/s; beide Räder herunterskaliert</translation>
    </message>
    <message>
        <source>kobuki: left wheel dropped</source>
        <translation>kobuki: linkes Rad abgesenkt</translation>
    </message>
    <message>
        <source>kobuki: right wheel dropped</source>
        <translation>kobuki: rechtes Rad abgesenkt</translation>
    </message>
    <message>
        <source>kobuki: centre bumper pressed</source>
        <translation>kobuki: mittlerer Stoßfänger gedrückt</translation>
    </message>
    <message>
        <source>kobuki: left bumper pressed</source>
        <translation>kobuki: linker Stoßfänger gedrückt</translation>
    </message>
    <message>
        <source>kobuki: right bumper pressed</source>
        <translation>kobuki: rechter Stoßfänger gedrückt</translation>
    </message>
</context>
<context>
    <name>MatchCommand</name>
    <message>
        <source>Match two images: matches, inliers, direction φ, yaw, mean |Δu| and |Δv|.</source>
        <translation>Zwei Bilder abgleichen: Matches, Inlier, Richtung φ, Gierwinkel, mittleres |Δu| und |Δv|.</translation>
    </message>
    <message>
        <source>The current view (camera 1), an image file.</source>
        <translation>Die aktuelle Ansicht (Kamera 1), eine Bilddatei.</translation>
    </message>
    <message>
        <source>The reference view (camera 2), the same size. φ &gt; 0: B was taken to the right of A.</source>
        <translation>Die Referenzansicht (Kamera 2), gleich groß. φ &gt; 0: B wurde rechts von A aufgenommen.</translation>
    </message>
    <message>
        <source>OpenCV calibration file (camera_matrix, distortion_coefficients, image_width, image_height). Without it a nominal camera is assumed: 62.2° horizontal field of view, square pixels, centred.</source>
        <translation>OpenCV-Kalibrierdatei (camera_matrix, distortion_coefficients, image_width, image_height). Ohne sie wird eine Nennkamera angenommen: 62,2° horizontales Sichtfeld, quadratische Pixel, zentriert.</translation>
    </message>
    <message>
        <source>file</source>
        <translation>Datei</translation>
    </message>
    <message>
        <source>Feature type: sift (default), orb or akaze.</source>
        <translation>Merkmalstyp: sift (Vorgabe), orb oder akaze.</translation>
    </message>
    <message>
        <source>type</source>
        <translation>typ</translation>
    </message>
    <message>
        <source>Write both images side by side with the matches drawn (inliers green, outliers red) to this PNG file.</source>
        <translation>Beide Bilder nebeneinander mit eingezeichneten Matches (Inlier grün, Ausreißer rot) in diese PNG-Datei schreiben.</translation>
    </message>
    <message>
        <source>Print a JSON object instead of text.</source>
        <translation>Ein JSON-Objekt statt Text ausgeben.</translation>
    </message>
    <message>
        <source>expects two image files, A and B (got %1)</source>
        <translation>erwartet werden zwei Bilddateien, A und B (erhalten: %1)</translation>
    </message>
    <message>
        <source>--features: unknown feature type '%1' (use sift, orb or akaze)</source>
        <translation>--features: unbekannter Merkmalstyp '%1' (sift, orb oder akaze verwenden)</translation>
    </message>
    <message>
        <source>%1 is %2×%3 but %4 is %5×%6: the two images must have the same size</source>
        <translation>%1 ist %2×%3, aber %4 ist %5×%6: beide Bilder müssen gleich groß sein</translation>
    </message>
    <message>
        <source>--out: %1</source>
        <translation>--out: %1</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>unbekannt</translation>
    </message>
    <message>
        <source>%1 (fx %2 px, fy %3 px, cx %4 px, cy %5 px)</source>
        <translation>%1 (fx %2 px, fy %3 px, cx %4 px, cy %5 px)</translation>
    </message>
    <message>
        <source>nominal, assumed because no --camera was given: %1° horizontal field of view across %2 px (fx = fy = %3 px, centred); φ and yaw are approximate</source>
        <translation>nominell, angenommen, weil kein --camera angegeben wurde: %1° horizontales Sichtfeld über %2 px (fx = fy = %3 px, zentriert); φ und Gierwinkel sind Näherungen</translation>
    </message>
    <message>
        <source>valid</source>
        <translation>gültig</translation>
    </message>
    <message>
        <source>Calibration file of the camera that took B, when another camera than A's (the second camera of a stereo pair). Needs --camera; A's mount applies to both.</source>
        <translation>Kalibrierdatei der Kamera, die B aufgenommen hat, wenn es eine andere als die von A ist (die zweite Kamera eines Stereopaars). Braucht --camera; die Montage von A gilt für beide.</translation>
    </message>
    <message>
        <source>With --camera: fit a general essential matrix (five degrees of freedom, tested for a planar scene) instead of a motion on a level floor (two), for a handheld camera or one that also pitches or rolls between the views.</source>
        <translation>Mit --camera: eine allgemeine Essential-Matrix anpassen (fünf Freiheitsgrade, auf eine ebene Szene geprüft) statt einer Bewegung auf ebenem Boden (zwei), für eine Handkamera oder eine, die sich zwischen den Ansichten auch neigt oder rollt.</translation>
    </message>
    <message>
        <source>--camera-b needs --camera (the calibration of A)</source>
        <translation>--camera-b braucht --camera (die Kalibrierung von A)</translation>
    </message>
    <message>
        <source>--%1: %2</source>
        <translation>--%1: %2</translation>
    </message>
    <message>
        <source>--%1: %2 is calibrated for %3×%4 images but the images are %5×%6</source>
        <translation>--%1: %2 ist für Bilder von %3×%4 kalibriert, die Bilder sind aber %5×%6</translation>
    </message>
    <message>
        <source>With --camera: keep the first matches (image-wide ratio test) instead of matching again among the pairs the estimated motion explains.</source>
        <translation>Mit --camera: die ersten Zuordnungen (Verhältnistest über das ganze Bild) behalten, statt unter den Paaren, die die geschätzte Bewegung erklärt, erneut zuzuordnen.</translation>
    </message>
</context>
<context>
    <name>MotionEstimator</name>
    <message>
        <source>too few matches for the epipolar geometry</source>
        <translation>zu wenige Matches für die Epipolargeometrie</translation>
    </message>
    <message>
        <source>too few matches agree with one epipolar geometry</source>
        <translation>zu wenige Matches stimmen mit einer Epipolargeometrie überein</translation>
    </message>
    <message>
        <source>the epipolar geometry could not be estimated</source>
        <translation>die Epipolargeometrie konnte nicht geschätzt werden</translation>
    </message>
    <message>
        <source>the baseline is too short for a direction (the views differ by a rotation only)</source>
        <translation>die Basislinie ist für eine Richtung zu kurz (die Ansichten unterscheiden sich nur durch eine Drehung)</translation>
    </message>
    <message>
        <source>the images (or the camera) differ in size</source>
        <translation>die Bilder (oder die Kameras) unterscheiden sich in der Größe</translation>
    </message>
    <message>
        <source>the feature sets are of different types</source>
        <translation>die Merkmalsmengen sind von unterschiedlichem Typ</translation>
    </message>
    <message>
        <source>one plane explains the matches and its two readings of the motion disagree: no direction</source>
        <translation>eine Ebene erklärt die Zuordnungen, und ihre zwei Deutungen der Bewegung widersprechen sich: keine Richtung</translation>
    </message>
    <message>
        <source>a general motion explains clearly more matches than one on a level floor: no direction (check the camera's calibration and mount)</source>
        <translation>eine allgemeine Bewegung erklärt deutlich mehr Zuordnungen als eine auf ebenem Boden: keine Richtung (Kalibrierung und Montage der Kamera prüfen)</translation>
    </message>
</context>
<context>
    <name>MountEstimation</name>
    <message numerus="yes">
        <source>only %n usable pair(s) of views (a turn of %1° or more, or travel with %2 px of parallax; at least 3 needed)</source>
        <translation>
            <numerusform>nur %n brauchbares Ansichtspaar (eine Drehung um %1° oder mehr oder Fahrt mit %2 px Parallaxe; mindestens 3 nötig)</numerusform>
            <numerusform>nur %n brauchbare Ansichtspaare (eine Drehung um %1° oder mehr oder Fahrt mit %2 px Parallaxe; mindestens 3 nötig)</numerusform>
        </translation>
    </message>
    <message>
        <source>the robot did not turn by %1° or more between views and travelled in one direction only: that fixes the camera's pitch but not its roll</source>
        <translation>der Roboter drehte sich zwischen den Ansichten nicht um %1° oder mehr und fuhr nur in eine Richtung: das bestimmt die Neigung der Kamera, aber nicht ihr Rollen</translation>
    </message>
    <message>
        <source>the motion leaves the floor's direction open (conditioning %1, at least %2 needed): teach with turns</source>
        <translation>die Bewegung lässt die Richtung des Bodens offen (Kondition %1, mindestens %2 nötig): mit Drehungen einlernen</translation>
    </message>
    <message>
        <source>the pairs of views disagree: ±%1° (at most ±%2°)</source>
        <translation>die Ansichtspaare widersprechen sich: ±%1° (höchstens ±%2°)</translation>
    </message>
</context>
<context>
    <name>MvhParameters</name>
    <message>
        <source>%1: expected a number, got '%2'</source>
        <translation>%1: erwartet wird eine Zahl, erhalten: '%2'</translation>
    </message>
    <message>
        <source>unknown parameter '%1' (known: %2)</source>
        <translation>unbekannter Parameter '%1' (bekannt: %2)</translation>
    </message>
</context>
<context>
    <name>Plot</name>
    <message>
        <source>%1: cannot encode PNG</source>
        <translation>%1: PNG kann nicht kodiert werden</translation>
    </message>
</context>
<context>
    <name>PortsCommand</name>
    <message>
        <source>List the serial ports a robot can be plugged into.</source>
        <translation>Die seriellen Schnittstellen auflisten, an die ein Roboter angeschlossen werden kann.</translation>
    </message>
    <message>
        <source>ports takes no argument</source>
        <translation>ports nimmt kein Argument</translation>
    </message>
    <message>
        <source>no serial ports found (pseudo-terminals from `retrace emulate` are not listed; use their /dev/pts/N path)</source>
        <translation>keine seriellen Schnittstellen gefunden (Pseudoterminals von `retrace emulate` werden nicht aufgeführt; ihren Pfad /dev/pts/N verwenden)</translation>
    </message>
</context>
<context>
    <name>QvnMilestones</name>
    <message>
        <source>teaching.qvn_segments: %1</source>
        <translation>teaching.qvn_segments: %1</translation>
    </message>
    <message>
        <source>'segments' must be an array</source>
        <translation>'segments' muss ein Array sein</translation>
    </message>
    <message>
        <source>segment %1: expected curvature_per_m, duration_s and features</source>
        <translation>Segment %1: erwartet werden curvature_per_m, duration_s und features</translation>
    </message>
    <message>
        <source>segment %1: a feature must be [u0, v0, u1, v1]</source>
        <translation>Segment %1: ein Merkmal muss [u0, v0, u1, v1] sein</translation>
    </message>
    <message>
        <source>not valid JSON at character %1: %2</source>
        <translation>kein gültiges JSON bei Zeichen %1: %2</translation>
    </message>
    <message>
        <source>segment %1: duration_s must be more than 0 s, got %2</source>
        <translation>Segment %1: duration_s muss größer als 0 s sein, erhalten: %2</translation>
    </message>
    <message>
        <source>segment %1: a feature's coordinates must be numbers</source>
        <translation>Segment %1: die Koordinaten eines Merkmals müssen Zahlen sein</translation>
    </message>
</context>
<context>
    <name>QvnTeach</name>
    <message>
        <source>%1: the world has no route to teach</source>
        <translation>%1: die Welt hat keine Route zum Einlernen</translation>
    </message>
    <message>
        <source>the camera did not open: %1</source>
        <translation>die Kamera ließ sich nicht öffnen: %1</translation>
    </message>
    <message>
        <source>the camera gave no frame</source>
        <translation>die Kamera lieferte kein Bild</translation>
    </message>
    <message>
        <source>teaching stopped: %1</source>
        <translation>Einlernen abgebrochen: %1</translation>
    </message>
    <message>
        <source>teaching did not finish within %1 s of simulated time</source>
        <translation>das Einlernen wurde nicht innerhalb von %1 s simulierter Zeit fertig</translation>
    </message>
</context>
<context>
    <name>RenderCommand</name>
    <message>
        <source>Render what the simulated camera sees at a pose.</source>
        <translation>Rendern, was die simulierte Kamera an einer Pose sieht.</translation>
    </message>
    <message>
        <source>The world file or builtin:NAME (required).</source>
        <translation>Die Weltdatei oder builtin:NAME (erforderlich).</translation>
    </message>
    <message>
        <source>The camera pose X,Z,HEADING in metres and degrees (heading 0 looks along +z, 90 along +x; required).</source>
        <translation>Die Kamerapose X,Z,RICHTUNG in Metern und Grad (Richtung 0 blickt entlang +z, 90 entlang +x; erforderlich).</translation>
    </message>
    <message>
        <source>Simulated time in seconds: moves people, opens doors, sets the exposure gain and the noise (default 0).</source>
        <translation>Simulierte Zeit in Sekunden: bewegt Personen, öffnet Türen, setzt Belichtungsverstärkung und Rauschen (Vorgabe 0).</translation>
    </message>
    <message>
        <source>Image width in pixels (default: the world camera's; give --height too).</source>
        <translation>Bildbreite in Pixeln (Vorgabe: die der Weltkamera; auch --height angeben).</translation>
    </message>
    <message>
        <source>Image height in pixels (with --width).</source>
        <translation>Bildhöhe in Pixeln (mit --width).</translation>
    </message>
    <message>
        <source>Render without sensor noise.</source>
        <translation>Ohne Sensorrauschen rendern.</translation>
    </message>
    <message>
        <source>Write a colour image (default: the world camera's setting).</source>
        <translation>Ein Farbbild schreiben (Vorgabe: Einstellung der Weltkamera).</translation>
    </message>
    <message>
        <source>The image file to write (.png, .jpg, .pgm; required).</source>
        <translation>Die zu schreibende Bilddatei (.png, .jpg, .pgm; erforderlich).</translation>
    </message>
    <message>
        <source>--pose: expected X,Z,HEADING (three numbers), got '%1'</source>
        <translation>--pose: erwartet wird X,Z,RICHTUNG (drei Zahlen), erhalten: '%1'</translation>
    </message>
    <message>
        <source>--width and --height go together</source>
        <translation>--width und --height gehören zusammen</translation>
    </message>
    <message>
        <source>--out: cannot write images of type '%1' (use .png, .jpg or .pgm)</source>
        <translation>--out: Bilder vom Typ '%1' können nicht geschrieben werden (.png, .jpg oder .pgm verwenden)</translation>
    </message>
    <message>
        <source>--world: %1</source>
        <translation>--world: %1</translation>
    </message>
    <message>
        <source>cannot encode the image as %1</source>
        <translation>das Bild kann nicht als %1 kodiert werden</translation>
    </message>
    <message>
        <source>%1: %2x%3 at (%4 m, %5 m, %6°), t = %7 s</source>
        <translation>%1: %2x%3 bei (%4 m, %5 m, %6°), t = %7 s</translation>
    </message>
    <message>
        <source>--out: %1</source>
        <translation>--out: %1</translation>
    </message>
    <message>
        <source>--out: a .%1 file holds grey images; the frame is in colour (--color or the world's camera): use .png or .jpg</source>
        <translation>--out: eine .%1-Datei enthält Graubilder; das Bild ist farbig (--color oder die Kamera der Welt): .png oder .jpg verwenden</translation>
    </message>
</context>
<context>
    <name>ReplayCommand</name>
    <message>
        <source>Replay a taught route in the simulator and report the waypoint errors.</source>
        <translation>Eine eingelernte Route im Simulator abfahren und die Wegpunktfehler ausgeben.</translation>
    </message>
    <message>
        <source>World file or builtin:NAME (default: the route's world).</source>
        <translation>Weltdatei oder builtin:NAME (Vorgabe: die Welt der Route).</translation>
    </message>
    <message>
        <source>world</source>
        <translation>Welt</translation>
    </message>
    <message>
        <source>Route folder (NAME.retrace).</source>
        <translation>Routenordner (NAME.retrace).</translation>
    </message>
    <message>
        <source>route</source>
        <translation>Route</translation>
    </message>
    <message>
        <source>method</source>
        <translation>Methode</translation>
    </message>
    <message>
        <source>m/s</source>
        <translation>m/s</translation>
    </message>
    <message>
        <source>Start pose (default: where the route was taught from).</source>
        <translation>Startpose (Vorgabe: der Ausgangspunkt beim Einlernen der Route).</translation>
    </message>
    <message>
        <source>x,z,heading</source>
        <translation>x,z,richtung</translation>
    </message>
    <message>
        <source>Seed of the odometry and sensor noise (default 1).</source>
        <translation>Startwert des Odometrie- und Sensorrauschens (Vorgabe 1).</translation>
    </message>
    <message>
        <source>n</source>
        <translation>n</translation>
    </message>
    <message>
        <source>Folder for report.json and telemetry.csv.</source>
        <translation>Ordner für report.json und telemetry.csv.</translation>
    </message>
    <message>
        <source>dir</source>
        <translation>ordner</translation>
    </message>
    <message>
        <source>name=value</source>
        <translation>name=wert</translation>
    </message>
    <message>
        <source>--param: %1</source>
        <translation>--param: %1</translation>
    </message>
    <message>
        <source>--start: expected X,Z,HEADING in metres and degrees, got '%1'</source>
        <translation>--start: erwartet wird X,Z,RICHTUNG in Metern und Grad, erhalten: '%1'</translation>
    </message>
    <message>
        <source>--world is required: the route names no world</source>
        <translation>--world ist erforderlich: die Route nennt keine Welt</translation>
    </message>
    <message>
        <source>success</source>
        <translation>Erfolg</translation>
    </message>
    <message>
        <source>failed: %1</source>
        <translation>fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>duration %1 s, distance %2 m, collisions %3</source>
        <translation>Dauer %1 s, Strecke %2 m, Kollisionen %3</translation>
    </message>
    <message>
        <source>waypoint %1 (%2): not reached</source>
        <translation>Wegpunkt %1 (%2): nicht erreicht</translation>
    </message>
    <message>
        <source>waypoint %1 (%2): lateral %3 cm, forward %4 cm, heading %5 deg, at %6 s</source>
        <translation>Wegpunkt %1 (%2): seitlich %3 cm, vorwärts %4 cm, Richtung %5 Grad, bei %6 s</translation>
    </message>
    <message>
        <source>waypoint %1 (%2): reached at %3 s</source>
        <translation>Wegpunkt %1 (%2): erreicht bei %3 s</translation>
    </message>
    <message>
        <source>wrote %1 and %2</source>
        <translation>%1 und %2 geschrieben</translation>
    </message>
    <message>
        <source>Also record the run as a dataset in this new folder (docs/dataset-format.md), for replay-offline.</source>
        <translation>Die Fahrt zusätzlich als Datensatz in diesem neuen Ordner aufzeichnen (docs/dataset-format.md), für replay-offline.</translation>
    </message>
    <message>
        <source>--record: %1</source>
        <translation>--record: %1</translation>
    </message>
    <message>
        <source>recorded %1 frames (%2 dropped) in %3</source>
        <translation>%1 Bilder aufgezeichnet (%2 verworfen) in %3</translation>
    </message>
    <message>
        <source>warning: the recording stopped: %1</source>
        <translation>Warnung: die Aufzeichnung wurde beendet: %1</translation>
    </message>
    <message>
        <source>mvh (default), mvh-disp, evh or qvn (qvn needs a route taught with --method qvn).</source>
        <translation>mvh (Vorgabe), mvh-disp, evh oder qvn (qvn braucht eine mit --method qvn eingelernte Route).</translation>
    </message>
    <message>
        <source>Maximal replay speed of mvh, mvh-disp and evh (default 0.5, 0.5, 0.3); the fixed speed of qvn (default 0.1).</source>
        <translation>Maximale Wiedergabegeschwindigkeit von mvh, mvh-disp und evh (Vorgabe 0,5, 0,5, 0,3); die feste Geschwindigkeit von qvn (Vorgabe 0,1).</translation>
    </message>
    <message>
        <source>Set a parameter of the method, e.g. arrival_dv_px=4 (repeatable).</source>
        <translation>Einen Parameter der Methode setzen, z. B. arrival_dv_px=4 (wiederholbar).</translation>
    </message>
    <message>
        <source>--method: expected one of %1, got '%2'</source>
        <translation>--method: erwartet wird eines von %1, erhalten: '%2'</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message numerus="yes">
        <source>extracted the features of %n reference image(s) into the route's feature cache</source>
        <translation>
            <numerusform>Merkmale von %n Referenzbild in den Merkmalscache der Route extrahiert</numerusform>
            <numerusform>Merkmale von %n Referenzbildern in den Merkmalscache der Route extrahiert</numerusform>
        </translation>
    </message>
    <message>
        <source>%1: the world's camera does not suit the route: %2</source>
        <translation>%1: Die Kamera der Welt passt nicht zur Route: %2</translation>
    </message>
</context>
<context>
    <name>ReplayMethod</name>
    <message>
        <source>MVH: multi-waypoint visual homing (the paper)</source>
        <translation>MVH: visuelles Homing über mehrere Wegpunkte (der Artikel)</translation>
    </message>
    <message>
        <source>MVH with arrival by mean sqrt(du²+dv²) (the paper's ablation)</source>
        <translation>MVH mit Ankunft über den Mittelwert von sqrt(du²+dv²) (die Ablation des Artikels)</translation>
    </message>
    <message>
        <source>EVH: epipole-based visual homing (baseline)</source>
        <translation>EVH: epipolbasiertes visuelles Homing (Vergleichsverfahren)</translation>
    </message>
    <message>
        <source>QVN: qualitative visual navigation, funnel lanes (baseline; needs a QVN route)</source>
        <translation>QVN: qualitative visuelle Navigation, Trichterspuren (Vergleichsverfahren; braucht eine QVN-Route)</translation>
    </message>
    <message>
        <source>%1: the route was taught for QVN; teach it for MVH</source>
        <translation>%1: die Route wurde für QVN eingelernt; für MVH einlernen</translation>
    </message>
    <message>
        <source>evh: the route was taught for QVN; teach it for MVH</source>
        <translation>evh: die Route wurde für QVN eingelernt; für MVH einlernen</translation>
    </message>
    <message>
        <source>qvn: the route has no QVN milestones; teach it with 'retrace teach --method qvn'</source>
        <translation>qvn: die Route hat keine QVN-Meilensteine; mit 'retrace teach --method qvn' einlernen</translation>
    </message>
    <message>
        <source>qvn: %1 milestone segments for %2 milestones</source>
        <translation>qvn: %1 Meilensteinsegmente für %2 Meilensteine</translation>
    </message>
    <message>
        <source>unknown method '%1' (known: %2)</source>
        <translation>unbekannte Methode '%1' (bekannt: %2)</translation>
    </message>
    <message>
        <source>%1: %2 reference feature sets for %3 waypoints</source>
        <translation>%1: %2 Referenz-Merkmalssätze für %3 Wegpunkte</translation>
    </message>
    <message>
        <source>teaching.qvn_segments: expected the milestones as JSON text</source>
        <translation>teaching.qvn_segments: erwartet werden die Meilensteine als JSON-Text</translation>
    </message>
</context>
<context>
    <name>ReplayOfflineCommand</name>
    <message>
        <source>Run the homing core over a recorded dataset without driving; write its telemetry.</source>
        <translation>Den Homing-Kern ohne Fahren über einen aufgezeichneten Datensatz laufen lassen; seine Telemetrie schreiben.</translation>
    </message>
    <message>
        <source>Recorded dataset folder (docs/dataset-format.md).</source>
        <translation>Ordner des aufgezeichneten Datensatzes (docs/dataset-format.md).</translation>
    </message>
    <message>
        <source>dir</source>
        <translation>ordner</translation>
    </message>
    <message>
        <source>Route folder (NAME.retrace).</source>
        <translation>Routenordner (NAME.retrace).</translation>
    </message>
    <message>
        <source>route</source>
        <translation>Route</translation>
    </message>
    <message>
        <source>mvh (default) or mvh-disp.</source>
        <translation>mvh (Vorgabe) oder mvh-disp.</translation>
    </message>
    <message>
        <source>method</source>
        <translation>Methode</translation>
    </message>
    <message>
        <source>Accept a dataset camera of another resolution or calibration.</source>
        <translation>Eine Datensatzkamera mit anderer Auflösung oder Kalibrierung akzeptieren.</translation>
    </message>
    <message>
        <source>--method: expected mvh or mvh-disp, got '%1'</source>
        <translation>--method: erwartet wird mvh oder mvh-disp, erhalten: '%1'</translation>
    </message>
    <message>
        <source>%1: the dataset holds no frames</source>
        <translation>%1: der Datensatz enthält keine Bilder</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>arrived at waypoint %1 at frame %2 (%3 s)</source>
        <translation>Wegpunkt %1 bei Bild %2 erreicht (%3 s)</translation>
    </message>
    <message>
        <source>%1 of %2 frames processed, final state %3</source>
        <translation>%1 von %2 Bildern verarbeitet, Endzustand %3</translation>
    </message>
    <message>
        <source>Folder for telemetry.csv, arrivals.csv and the trajectories in TUM format (odometry.tum, ground_truth.tum).</source>
        <translation>Ordner für telemetry.csv, arrivals.csv und die Trajektorien im TUM-Format (odometry.tum, ground_truth.tum).</translation>
    </message>
    <message>
        <source>wrote %1</source>
        <translation>%1 geschrieben</translation>
    </message>
</context>
<context>
    <name>ReplayReport</name>
    <message>
        <source>%1: missing</source>
        <translation>%1: fehlt</translation>
    </message>
</context>
<context>
    <name>ReplayRoute</name>
    <message>
        <source>unknown replay method '%1'</source>
        <translation>unbekannte Wiedergabemethode '%1'</translation>
    </message>
    <message>
        <source>The route %1 has no waypoints.</source>
        <translation>Die Route %1 hat keine Wegpunkte.</translation>
    </message>
    <message>
        <source>The route %1 has no QVN milestones, which %2 needs. Teach a route for QVN with 'retrace teach --method qvn', or choose mvh, mvh-disp or evh.</source>
        <translation>Die Route %1 hat keine QVN-Meilensteine, die %2 braucht. Lernen Sie eine Route für QVN mit 'retrace teach --method qvn' ein, oder wählen Sie mvh, mvh-disp oder evh.</translation>
    </message>
    <message>
        <source>The route %1 was taught for QVN (milestones, no waypoints to home to), which %2 cannot replay. Choose qvn, or teach a route in Teach mode or with 'retrace teach'.</source>
        <translation>Die Route %1 wurde für QVN eingelernt (Meilensteine, keine Wegpunkte zum Anfahren), die %2 nicht wiedergeben kann. Wählen Sie qvn, oder lernen Sie eine Route im Einlernmodus oder mit 'retrace teach' ein.</translation>
    </message>
</context>
<context>
    <name>ReplayRun</name>
    <message>
        <source>stopped by a fault: %1</source>
        <translation>durch eine Störung angehalten: %1</translation>
    </message>
    <message>
        <source>stopped by the operator</source>
        <translation>vom Bediener angehalten</translation>
    </message>
    <message>
        <source>the camera did not open: %1</source>
        <translation>die Kamera ließ sich nicht öffnen: %1</translation>
    </message>
    <message>
        <source>the replay was abandoned</source>
        <translation>die Wiederholung wurde abgebrochen</translation>
    </message>
    <message>
        <source>%1: the folder cannot be created</source>
        <translation>%1: der Ordner kann nicht angelegt werden</translation>
    </message>
    <message>
        <source>the camera gave no frame</source>
        <translation>die Kamera lieferte kein Bild</translation>
    </message>
    <message>
        <source>the camera delivers no frames</source>
        <translation>die Kamera liefert keine Bilder</translation>
    </message>
    <message>
        <source>lost at waypoint %1: %2</source>
        <translation>verloren bei Wegpunkt %1: %2</translation>
    </message>
    <message>
        <source>collision: %1</source>
        <translation>Kollision: %1</translation>
    </message>
    <message>
        <source>timed out after %1 s at waypoint %2</source>
        <translation>Zeitüberschreitung nach %1 s bei Wegpunkt %2</translation>
    </message>
    <message>
        <source>not every waypoint was reached</source>
        <translation>nicht jeder Wegpunkt wurde erreicht</translation>
    </message>
</context>
<context>
    <name>ReplaySummary</name>
    <message>
        <source>&lt;b&gt;Route finished.&lt;/b&gt; </source>
        <translation>&lt;b&gt;Route beendet.&lt;/b&gt; </translation>
    </message>
    <message>
        <source>&lt;b&gt;The replay did not finish:&lt;/b&gt; %1. </source>
        <translation>&lt;b&gt;Die Wiedergabe wurde nicht beendet:&lt;/b&gt; %1. </translation>
    </message>
    <message>
        <source>Duration %1 s, distance %2 m, %3 of %4 waypoints reached.</source>
        <translation>Dauer %1 s, Strecke %2 m, %3 von %4 Wegpunkten erreicht.</translation>
    </message>
    <message>
        <source>%1: %2/%3 cm</source>
        <translation>%1: %2/%3 cm</translation>
    </message>
    <message>
        <source>Errors (lateral/forward): %1</source>
        <translation>Fehler (seitlich/vorwärts): %1</translation>
    </message>
</context>
<context>
    <name>RigFactory</name>
    <message>
        <source>robot %1: %2</source>
        <translation>Roboter %1: %2</translation>
    </message>
    <message>
        <source>camera %1: %2</source>
        <translation>Kamera %1: %2</translation>
    </message>
    <message>
        <source>robot %1 did not open: %2</source>
        <translation>Roboter %1 ließ sich nicht öffnen: %2</translation>
    </message>
    <message>
        <source>camera %1 did not open: %2</source>
        <translation>Kamera %1 ließ sich nicht öffnen: %2</translation>
    </message>
    <message>
        <source>robot: %1</source>
        <translation>Roboter: %1</translation>
    </message>
    <message>
        <source>robot %1 with camera %2: the simulator's camera only sees the simulated robot; use sim: for both, or a real robot with a real camera</source>
        <translation>Roboter %1 mit Kamera %2: Die Kamera des Simulators sieht nur den simulierten Roboter; verwenden Sie sim: für beide oder einen echten Roboter mit einer echten Kamera</translation>
    </message>
</context>
<context>
    <name>RobotFactory</name>
    <message>
        <source>sim: takes no path, got '%1' in '%2'</source>
        <translation>sim: nimmt keinen Pfad, erhalten: '%1' in '%2'</translation>
    </message>
    <message>
        <source>'%1' needs a simulated world, and none is loaded</source>
        <translation>'%1' braucht eine simulierte Welt, und keine ist geladen</translation>
    </message>
    <message>
        <source>'%1' names no serial port (e.g. %2:/dev/ttyUSB0)</source>
        <translation>'%1' nennt keine serielle Schnittstelle (z. B. %2:/dev/ttyUSB0)</translation>
    </message>
    <message>
        <source>'%1' needs %2 (e.g. arduino:/dev/ttyACM0?ticks_per_m=1000&amp;base_m=0.3)</source>
        <translation>'%1' braucht %2 (z. B. arduino:/dev/ttyACM0?ticks_per_m=1000&amp;base_m=0.3)</translation>
    </message>
    <message>
        <source>bad value '%1' for %2 in '%3' (expected a number)</source>
        <translation>ungültiger Wert '%1' für %2 in '%3' (erwartet wird eine Zahl)</translation>
    </message>
    <message>
        <source>%1=%2 is out of range in '%3' (expected %4 to %5)</source>
        <translation>%1=%2 liegt außerhalb des Bereichs in '%3' (erwartet: %4 bis %5)</translation>
    </message>
    <message>
        <source>bad value '%1' for %2 in '%3' (expected a whole number)</source>
        <translation>ungültiger Wert '%1' für %2 in '%3' (erwartet wird eine ganze Zahl)</translation>
    </message>
    <message>
        <source>unknown key '%1' for %2: (known: %3)</source>
        <translation>unbekannter Schlüssel '%1' für %2: (bekannt: %3)</translation>
    </message>
    <message>
        <source>'%1' is not a robot URI (expected scheme:path?key=value, e.g. sim: or create2:/dev/ttyUSB0)</source>
        <translation>'%1' ist keine Roboter-URI (erwartet: schema:pfad?schlüssel=wert, z. B. sim: oder create2:/dev/ttyUSB0)</translation>
    </message>
    <message>
        <source>bad robot scheme '%1' in '%2'</source>
        <translation>ungültiges Roboterschema '%1' in '%2'</translation>
    </message>
    <message>
        <source>bad query item '%1' in '%2' (expected key=value)</source>
        <translation>ungültiger Abfrageteil '%1' in '%2' (erwartet: schlüssel=wert)</translation>
    </message>
    <message>
        <source>key '%1' given twice in '%2'</source>
        <translation>Schlüssel '%1' zweimal angegeben in '%2'</translation>
    </message>
    <message>
        <source>unknown robot scheme '%1' (known: %2)</source>
        <translation>unbekanntes Roboterschema '%1' (bekannt: %2)</translation>
    </message>
</context>
<context>
    <name>RouteCheckBenchmark</name>
    <message>
        <source>retrace route check %1 failed (exit %2)</source>
        <translation>retrace route check %1 fehlgeschlagen (Exit-Code %2)</translation>
    </message>
</context>
<context>
    <name>RouteChecks</name>
    <message>
        <source>The camera intrinsics are missing or unusable (fx %1 px, fy %2 px, cx %3 px, cy %4 px for %5x%6): the replay cannot recover the direction to a waypoint. Calibrate the camera (Tools &gt; Calibrate camera) and teach again.</source>
        <translation>Die inneren Kameraparameter fehlen oder sind unbrauchbar (fx %1 px, fy %2 px, cx %3 px, cy %4 px bei %5x%6): Die Wiedergabe kann die Richtung zu einem Wegpunkt nicht bestimmen. Kalibrieren Sie die Kamera (Werkzeuge &gt; Kamera kalibrieren) und lernen Sie neu ein.</translation>
    </message>
    <message>
        <source>The route has no waypoints.</source>
        <translation>Die Route hat keine Wegpunkte.</translation>
    </message>
    <message>
        <source>The route has no final waypoint: the replay will not align the heading at the end. Make waypoint %1 final.</source>
        <translation>Die Route hat keinen Zielwegpunkt: Die Wiedergabe richtet die Ausrichtung am Ende nicht aus. Machen Sie Wegpunkt %1 zum Ziel.</translation>
    </message>
    <message>
        <source>Waypoints %1 and %2 share only %3 feature matches (MVH needs %4 to find the next waypoint): the robot will likely get lost here. Insert a waypoint between them, or retake one.</source>
        <translation>Die Wegpunkte %1 und %2 haben nur %3 gemeinsame Merkmalszuordnungen (MVH braucht %4, um den nächsten Wegpunkt zu finden): Der Roboter verirrt sich hier wahrscheinlich. Fügen Sie einen Wegpunkt dazwischen ein oder nehmen Sie einen neu auf.</translation>
    </message>
</context>
<context>
    <name>RouteCommand</name>
    <message>
        <source>Check a route folder (route check R) or list its waypoints (route info R).</source>
        <translation>Einen Routenordner prüfen (route check R) oder seine Wegpunkte auflisten (route info R).</translation>
    </message>
    <message>
        <source>check: validate the route and print a summary; info: list the waypoints.</source>
        <translation>check: die Route prüfen und eine Zusammenfassung ausgeben; info: die Wegpunkte auflisten.</translation>
    </message>
    <message>
        <source>The route folder (NAME.retrace).</source>
        <translation>Der Routenordner (NAME.retrace).</translation>
    </message>
    <message numerus="yes">
        <source>expected 'check ROUTE' or 'info ROUTE', got %n argument(s)</source>
        <translation>
            <numerusform>erwartet wird 'check ROUTE' oder 'info ROUTE', erhalten: %n Argument</numerusform>
            <numerusform>erwartet wird 'check ROUTE' oder 'info ROUTE', erhalten: %n Argumente</numerusform>
        </translation>
    </message>
    <message>
        <source>unknown action '%1'; expected check or info</source>
        <translation>unbekannte Aktion '%1'; erwartet wird check oder info</translation>
    </message>
    <message>
        <source>note: %1</source>
        <translation>Hinweis: %1</translation>
    </message>
    <message>
        <source>route:         %1 (%2)</source>
        <translation>Route:         %1 (%2)</translation>
    </message>
    <message>
        <source>created:       %1</source>
        <translation>erstellt:      %1</translation>
    </message>
    <message>
        <source>camera:        %1x%2 px, fx %3 px, fy %4 px, cx %5 px, cy %6 px, k1 %7, k2 %8</source>
        <translation>Kamera:        %1x%2 px, fx %3 px, fy %4 px, cx %5 px, cy %6 px, k1 %7, k2 %8</translation>
    </message>
    <message>
        <source>features:      %1</source>
        <translation>Merkmale:      %1</translation>
    </message>
    <message>
        <source>world:         %1</source>
        <translation>Welt:          %1</translation>
    </message>
    <message>
        <source>teaching:      %1</source>
        <translation>Einlernen:     %1</translation>
    </message>
    <message>
        <source>waypoints:     %1 (%2 intermediate, %3 stop, %4 final)</source>
        <translation>Wegpunkte:     %1 (%2 Zwischenpunkte, %3 Halt, %4 Ziel)</translation>
    </message>
    <message>
        <source>taught length: %1 m (odometry), over %2 s</source>
        <translation>Lernstrecke:   %1 m (Odometrie), in %2 s</translation>
    </message>
    <message>
        <source>feature cache: empty (%1; built on first use)</source>
        <translation>Merkmalscache: leer (%1; wird bei der ersten Nutzung angelegt)</translation>
    </message>
    <message>
        <source>feature cache: %1 of %2 images (%3; parameters: %4)</source>
        <translation>Merkmalscache: %1 von %2 Bildern (%3; Parameter: %4)</translation>
    </message>
    <message>
        <source>notes:         %1</source>
        <translation>Notizen:       %1</translation>
    </message>
    <message>
        <source>warning: the route has no final waypoint; a replay will not align the heading at its end</source>
        <translation>Warnung: die Route hat keinen Zielwegpunkt; eine Wiedergabe richtet an ihrem Ende die Richtung nicht aus</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n waypoint(s)</source>
        <translation>
            <numerusform>%1: %n Wegpunkt</numerusform>
            <numerusform>%1: %n Wegpunkte</numerusform>
        </translation>
    </message>
    <message>
        <source>odometry %1</source>
        <translation>Odometrie %1</translation>
    </message>
    <message>
        <source>truth %1</source>
        <translation>Ground Truth %1</translation>
    </message>
    <message>
        <source>t %1 s</source>
        <translation>t %1 s</translation>
    </message>
    <message>
        <source>poses are (x_m, z_m, heading_deg)</source>
        <translation>Posen sind (x_m, z_m, heading_deg)</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>warning: feature cache file %1; its features are computed again on first use</source>
        <translation>Warnung: Merkmalscache-Datei %1; ihre Merkmale werden bei der ersten Verwendung neu berechnet</translation>
    </message>
    <message>
        <source>, p1 %1, p2 %2, k3 %3</source>
        <translation>, p1 %1, p2 %2, k3 %3</translation>
    </message>
    <message>
        <source>camera mount:  %1</source>
        <translation>Montage:       %1</translation>
    </message>
</context>
<context>
    <name>RouteJournal</name>
    <message>
        <source>the journal is already open</source>
        <translation>das Journal ist bereits geöffnet</translation>
    </message>
    <message>
        <source>already exists; recover or discard it first</source>
        <translation>existiert bereits; zuerst wiederherstellen oder verwerfen</translation>
    </message>
    <message>
        <source>cannot create: %1</source>
        <translation>kann nicht angelegt werden: %1</translation>
    </message>
    <message>
        <source>the journal is not open</source>
        <translation>das Journal ist nicht geöffnet</translation>
    </message>
    <message>
        <source>the image cannot be encoded as PNG</source>
        <translation>das Bild kann nicht als PNG kodiert werden</translation>
    </message>
    <message>
        <source>cannot write: %1</source>
        <translation>kann nicht geschrieben werden: %1</translation>
    </message>
    <message>
        <source>no such waypoint</source>
        <translation>kein solcher Wegpunkt</translation>
    </message>
    <message>
        <source>cannot remove %1: %2</source>
        <translation>%1 kann nicht entfernt werden: %2</translation>
    </message>
    <message>
        <source>cannot remove: %1</source>
        <translation>kann nicht entfernt werden: %1</translation>
    </message>
    <message numerus="yes">
        <source>recovered %n waypoint(s) from the autosave %1</source>
        <translation>
            <numerusform>%n Wegpunkt aus der automatischen Sicherung %1 wiederhergestellt</numerusform>
            <numerusform>%n Wegpunkte aus der automatischen Sicherung %1 wiederhergestellt</numerusform>
        </translation>
    </message>
    <message>
        <source>cannot create the folder</source>
        <translation>der Ordner kann nicht angelegt werden</translation>
    </message>
</context>
<context>
    <name>RouteJson</name>
    <message>
        <source>expected %1, got %2: waypoints must be listed in order with indices 0, 1, 2, ...</source>
        <translation>erwartet wird %1, erhalten: %2: Wegpunkte müssen der Reihe nach mit den Indizes 0, 1, 2, ... aufgeführt sein</translation>
    </message>
    <message>
        <source>expected "intermediate", "stop" or "final", got "%1"</source>
        <translation>erwartet wird "intermediate", "stop" oder "final", erhalten: "%1"</translation>
    </message>
    <message>
        <source>expected a relative path inside the route folder, got "%1"</source>
        <translation>erwartet wird ein relativer Pfad innerhalb des Routenordners, erhalten: "%1"</translation>
    </message>
    <message>
        <source>must be a finite number</source>
        <translation>muss eine endliche Zahl sein</translation>
    </message>
    <message>
        <source>the image is empty</source>
        <translation>das Bild ist leer</translation>
    </message>
    <message>
        <source>expected an 8-bit grey or BGR image, got %1 channel(s) of %2 bits</source>
        <translation>erwartet wird ein 8-Bit-Grau- oder BGR-Bild, erhalten: %1 Kanal/Kanäle mit %2 Bit</translation>
    </message>
    <message>
        <source>the image is %1x%2 but the camera is %3x%4</source>
        <translation>das Bild ist %1x%2, die Kamera aber %3x%4</translation>
    </message>
    <message>
        <source>expected an ISO 8601 date and time such as "2024-05-01T12:00:00Z", got "%1"</source>
        <translation>erwartet werden Datum und Uhrzeit nach ISO 8601, etwa "2024-05-01T12:00:00Z", erhalten: "%1"</translation>
    </message>
    <message>
        <source>expected "sift", "orb" or "akaze", got "%1"</source>
        <translation>erwartet wird "sift", "orb" oder "akaze", erhalten: "%1"</translation>
    </message>
    <message>
        <source>the route has no name</source>
        <translation>die Route hat keinen Namen</translation>
    </message>
    <message>
        <source>not a valid date and time</source>
        <translation>kein gültiges Datum mit Uhrzeit</translation>
    </message>
    <message>
        <source>the resolution %1x%2 is not positive</source>
        <translation>die Auflösung %1x%2 ist nicht positiv</translation>
    </message>
    <message>
        <source>must be positive, got %1</source>
        <translation>muss positiv sein, erhalten: %1</translation>
    </message>
    <message>
        <source>expected a number, string or boolean, got %1</source>
        <translation>erwartet wird eine Zahl, eine Zeichenkette oder ein Wahrheitswert, erhalten: %1</translation>
    </message>
    <message>
        <source>the route has no waypoints</source>
        <translation>die Route hat keine Wegpunkte</translation>
    </message>
    <message>
        <source>expected a time of 0 s or later, got %1</source>
        <translation>erwartet wird eine Zeit ab 0 s, erhalten: %1</translation>
    </message>
    <message>
        <source>%1 s is earlier than the %2 s of waypoint %3; timestamps must not decrease</source>
        <translation>%1 s liegt vor den %2 s von Wegpunkt %3; Zeitstempel dürfen nicht abnehmen</translation>
    </message>
    <message>
        <source>only the last waypoint (waypoint %1) may be "final"</source>
        <translation>nur der letzte Wegpunkt (Wegpunkt %1) darf „final“ sein</translation>
    </message>
    <message>
        <source>unknown mount source '%1' (use assumed, calibration, estimated or world)</source>
        <translation>unbekannte Herkunft der Montage '%1' (assumed, calibration, estimated oder world verwenden)</translation>
    </message>
    <message>
        <source>must be within ±%1°, got %2</source>
        <translation>muss innerhalb von ±%1° liegen, erhalten: %2</translation>
    </message>
</context>
<context>
    <name>RoutePrompts</name>
    <message numerus="yes">
        <source>The route checks found %n problem(s) that may make the replay fail.</source>
        <translation>
            <numerusform>Die Routenprüfung hat %n Problem gefunden, an dem die Wiedergabe scheitern kann.</numerusform>
            <numerusform>Die Routenprüfung hat %n Probleme gefunden, an denen die Wiedergabe scheitern kann.</numerusform>
        </translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message>
        <source>The route "%1" has unsaved changes.</source>
        <translation>Die Route "%1" hat ungespeicherte Änderungen.</translation>
    </message>
    <message>
        <source>Save them before going on?</source>
        <translation>Vor dem Fortfahren speichern?</translation>
    </message>
    <message>
        <source>Not saved</source>
        <translation>Nicht gespeichert</translation>
    </message>
    <message>
        <source>Replay this route?</source>
        <translation>Diese Route wiedergeben?</translation>
    </message>
    <message>
        <source>Replay anyway?</source>
        <translation>Trotzdem wiedergeben?</translation>
    </message>
</context>
<context>
    <name>RouteStorage</name>
    <message>
        <source>the route is missing and its backup %1 from an interrupted save cannot be moved back: %2</source>
        <translation>die Route fehlt, und ihre Sicherung %1 aus einem unterbrochenen Speichervorgang kann nicht zurückverschoben werden: %2</translation>
    </message>
    <message>
        <source>%1: recovered the last good copy from the backup of an interrupted save</source>
        <translation>%1: die letzte gute Kopie aus der Sicherung eines unterbrochenen Speichervorgangs wiederhergestellt</translation>
    </message>
    <message>
        <source>the route folder does not exist</source>
        <translation>der Routenordner existiert nicht</translation>
    </message>
    <message>
        <source> (a backup exists: %1)</source>
        <translation> (eine Sicherung existiert: %1)</translation>
    </message>
    <message>
        <source> (an unfinished save left %1, which is not a complete route)</source>
        <translation> (ein unvollständiger Speichervorgang hinterließ %1, das keine vollständige Route ist)</translation>
    </message>
    <message>
        <source>not a folder; a route is a NAME.retrace folder with route.json and images/</source>
        <translation>kein Ordner; eine Route ist ein Ordner NAME.retrace mit route.json und images/</translation>
    </message>
    <message>
        <source>%1: ignored %2, left by an interrupted save; the next save removes it</source>
        <translation>%1: %2 ignoriert, von einem unterbrochenen Speichervorgang hinterlassen; das nächste Speichern entfernt es</translation>
    </message>
    <message>
        <source>the file does not exist</source>
        <translation>die Datei existiert nicht</translation>
    </message>
    <message>
        <source>the image file "%1" does not exist</source>
        <translation>die Bilddatei "%1" existiert nicht</translation>
    </message>
    <message>
        <source>cannot save: the folder %1 does not exist</source>
        <translation>Speichern nicht möglich: der Ordner %1 existiert nicht</translation>
    </message>
    <message>
        <source>cannot save: a file of that name is in the way</source>
        <translation>Speichern nicht möglich: eine Datei gleichen Namens steht im Weg</translation>
    </message>
    <message>
        <source>cannot remove %1, left by an interrupted save: %2</source>
        <translation>%1, von einem unterbrochenen Speichervorgang hinterlassen, kann nicht entfernt werden: %2</translation>
    </message>
    <message>
        <source>cannot remove %1: %2</source>
        <translation>%1 kann nicht entfernt werden: %2</translation>
    </message>
    <message>
        <source>; the previous copy is unchanged</source>
        <translation>; die vorherige Kopie ist unverändert</translation>
    </message>
    <message>
        <source>cannot create the temporary folder: %1</source>
        <translation>der temporäre Ordner kann nicht angelegt werden: %1</translation>
    </message>
    <message>
        <source>cannot find a free temporary folder name</source>
        <translation>kein freier Name für einen temporären Ordner gefunden</translation>
    </message>
    <message>
        <source>cannot create: %1</source>
        <translation>kann nicht angelegt werden: %1</translation>
    </message>
    <message>
        <source>cannot link or copy %1 here: %2</source>
        <translation>%1 kann hier nicht verlinkt oder kopiert werden: %2</translation>
    </message>
    <message>
        <source>the image cannot be encoded as PNG</source>
        <translation>das Bild kann nicht als PNG kodiert werden</translation>
    </message>
    <message>
        <source>cannot write: %1</source>
        <translation>kann nicht geschrieben werden: %1</translation>
    </message>
    <message>
        <source>cannot move the previous copy aside to %1: %2</source>
        <translation>die vorherige Kopie kann nicht nach %1 beiseitegelegt werden: %2</translation>
    </message>
    <message>
        <source>cannot move the new copy %1 into place: %2</source>
        <translation>die neue Kopie %1 kann nicht an ihren Platz verschoben werden: %2</translation>
    </message>
    <message>
        <source>; the previous copy is in %1 (%2) and the next load moves it back</source>
        <translation>; die vorherige Kopie liegt in %1 (%2), und das nächste Laden verschiebt sie zurück</translation>
    </message>
    <message>
        <source>cannot remove the previous copy %1: %2; the next save removes it</source>
        <translation>die vorherige Kopie %1 kann nicht entfernt werden: %2; das nächste Speichern entfernt sie</translation>
    </message>
    <message>
        <source>it holds other things and no route.json</source>
        <translation>er enthält anderes und keine route.json</translation>
    </message>
    <message>
        <source>its route.json cannot be read: %1</source>
        <translation>seine route.json kann nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>its route.json is not a route (%1)</source>
        <translation>seine route.json ist keine Route (%1)</translation>
    </message>
    <message>
        <source>its contents cannot be listed</source>
        <translation>sein Inhalt kann nicht aufgelistet werden</translation>
    </message>
    <message>
        <source>not a route folder: %1. A save replaces the whole folder, so only an empty folder or a route is replaced; choose another name</source>
        <translation>kein Routenordner: %1. Speichern ersetzt den ganzen Ordner, daher wird nur ein leerer Ordner oder eine Route ersetzt; wählen Sie einen anderen Namen</translation>
    </message>
    <message>
        <source>the image file "%1" leads outside the route folder (to %2); a route's images must be inside its folder</source>
        <translation>die Bilddatei "%1" führt aus dem Routenordner hinaus (nach %2); die Bilder einer Route müssen in ihrem Ordner liegen</translation>
    </message>
</context>
<context>
    <name>SerialDialect</name>
    <message>
        <source>%1 bad checksums, %2 bytes skipped so far</source>
        <translation>bisher %1 fehlerhafte Prüfsummen, %2 Byte übersprungen</translation>
    </message>
</context>
<context>
    <name>SerialRobot</name>
    <message>
        <source>cannot open %1: %2</source>
        <translation>%1 kann nicht geöffnet werden: %2</translation>
    </message>
    <message>
        <source>no valid data from the robot on %1 for %2 ms</source>
        <translation>seit %2 ms keine gültigen Daten vom Roboter an %1</translation>
    </message>
    <message>
        <source>the serial link on %1 is gone: %2</source>
        <translation>die serielle Verbindung an %1 ist weg: %2</translation>
    </message>
    <message>
        <source>the robot on %1 answers again; stopped until the operator resumes</source>
        <translation>der Roboter an %1 antwortet wieder; angehalten, bis der Bediener fortsetzt</translation>
    </message>
    <message>
        <source>bad data from the robot on %1 (%2); skipped, reported once per connection</source>
        <translation>fehlerhafte Daten vom Roboter an %1 (%2); übersprungen, einmal pro Verbindung gemeldet</translation>
    </message>
    <message>
        <source>robot on %1: %2 (reported once per connection)</source>
        <translation>Roboter an %1: %2 (einmal pro Verbindung gemeldet)</translation>
    </message>
</context>
<context>
    <name>SimTeach</name>
    <message>
        <source>%1: the world has no route to teach</source>
        <translation>%1: die Welt hat keine Route zum Einlernen</translation>
    </message>
    <message>
        <source>the camera did not open: %1</source>
        <translation>die Kamera ließ sich nicht öffnen: %1</translation>
    </message>
    <message>
        <source>the camera gave no frame</source>
        <translation>die Kamera lieferte kein Bild</translation>
    </message>
    <message>
        <source>teaching stopped: %1</source>
        <translation>Einlernen abgebrochen: %1</translation>
    </message>
    <message>
        <source>teaching did not finish within %1 s of simulated time</source>
        <translation>das Einlernen wurde nicht innerhalb von %1 s simulierter Zeit fertig</translation>
    </message>
</context>
<context>
    <name>StrictJson</name>
    <message>
        <source>nested deeper than %1 objects and arrays</source>
        <translation>tiefer als %1 Objekte und Arrays verschachtelt</translation>
    </message>
    <message>
        <source>duplicate key "%1"</source>
        <translation>doppelter Schlüssel "%1"</translation>
    </message>
    <message>
        <source> (first at line %1, column %2)</source>
        <translation> (zuerst in Zeile %1, Spalte %2)</translation>
    </message>
    <message>
        <source>a raw control character (byte 0x%1) in a %2</source>
        <translation>ein rohes Steuerzeichen (Byte 0x%1) in %2</translation>
    </message>
    <message>
        <source>a NUL character (\u0000) in a %1</source>
        <translation>ein NUL-Zeichen (\u0000) in %1</translation>
    </message>
    <message>
        <source>key</source>
        <translation>einem Schlüssel</translation>
    </message>
    <message>
        <source>string</source>
        <translation>einer Zeichenkette</translation>
    </message>
    <message>
        <source>%1 at line %2, column %3</source>
        <translation>%1 in Zeile %2, Spalte %3</translation>
    </message>
    <message>
        <source>not a JSON object</source>
        <translation>kein JSON-Objekt</translation>
    </message>
</context>
<context>
    <name>Table1</name>
    <message>
        <source>MVH, taught by the scripted operator at 10 cm/s and 4°/s, replayed from the teaching start at up to 0.5 m/s; %1 trial(s) per route, seed %2. Largest waypoint error: the largest |lateral| or |forward| error over all waypoints.</source>
        <translation>MVH, vom geskripteten Bediener mit 10 cm/s und 4°/s eingelernt, vom Lernstart aus mit bis zu 0,5 m/s wiedergegeben; %1 Durchlauf/Durchläufe pro Route, Startwert %2. Größter Wegpunktfehler: der größte Betrag des seitlichen oder des Vorwärtsfehlers über alle Wegpunkte.</translation>
    </message>
</context>
<context>
    <name>Table2</name>
    <message>
        <source>the taught route has no waypoint</source>
        <translation>die eingelernte Route hat keinen Wegpunkt</translation>
    </message>
    <message>
        <source>%1 trials, seed %2. Start: lateral offset within ±0.5 m, forward 1.0–2.0 m behind the waypoint, heading within ±15°, a new scene seed per trial. Success: the replay finished and the final position is within 17 cm. Means of |error| over the successful trials.</source>
        <translation>%1 Durchläufe, Startwert %2. Start: seitlicher Versatz innerhalb ±0,5 m, 1,0–2,0 m hinter dem Wegpunkt, Richtung innerhalb ±15°, ein neuer Szenen-Startwert pro Durchlauf. Erfolg: die Wiedergabe endete und die Endposition liegt innerhalb von 17 cm. Mittelwerte von |Fehler| über die erfolgreichen Durchläufe.</translation>
    </message>
    <message>
        <source>Per-trial results are in table2.json; the plot is table2-errors.png.</source>
        <translation>Die Ergebnisse je Durchlauf stehen in table2.json; das Diagramm ist table2-errors.png.</translation>
    </message>
</context>
<context>
    <name>Table3</name>
    <message>
        <source>teaching failed: %1</source>
        <translation>Einlernen fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>MVH route %1 m (%2 waypoints), QVN route %3 m (%4 milestones, corners rounded on %5 m). %6 trials per cell, seed %7, start offsets within ±5 cm and ±2°. MVH takes the speed as its maximum, QVN as its fixed speed. Errors at the final waypoint, in its frame; failures: the replay did not finish or ended more than 17 cm away.</source>
        <translation>MVH-Route %1 m (%2 Wegpunkte), QVN-Route %3 m (%4 Meilensteine, Ecken auf %5 m abgerundet). %6 Durchläufe pro Zelle, Startwert %7, Startversatz innerhalb ±5 cm und ±2°. MVH nimmt die Geschwindigkeit als Höchstwert, QVN als feste Geschwindigkeit. Fehler am letzten Wegpunkt, in dessen Bezugssystem; Fehlschläge: die Wiedergabe endete nicht oder mehr als 17 cm entfernt.</translation>
    </message>
    <message>
        <source>Per-trial results and failure reasons are in table3.json.</source>
        <translation>Die Ergebnisse je Durchlauf und die Gründe der Fehlschläge stehen in table3.json.</translation>
    </message>
</context>
<context>
    <name>TeachCommand</name>
    <message>
        <source>Teach a simulated world's route with the scripted operator and save it.</source>
        <translation>Die Route einer simulierten Welt mit dem geskripteten Bediener einlernen und speichern.</translation>
    </message>
    <message>
        <source>World file or builtin:NAME.</source>
        <translation>Weltdatei oder builtin:NAME.</translation>
    </message>
    <message>
        <source>world</source>
        <translation>Welt</translation>
    </message>
    <message>
        <source>Route folder to write (NAME.retrace).</source>
        <translation>Zu schreibender Routenordner (NAME.retrace).</translation>
    </message>
    <message>
        <source>route</source>
        <translation>Route</translation>
    </message>
    <message>
        <source>Teaching speed (default 0.1).</source>
        <translation>Geschwindigkeit beim Einlernen (Vorgabe 0,1).</translation>
    </message>
    <message>
        <source>m/s</source>
        <translation>m/s</translation>
    </message>
    <message>
        <source>Teaching turn rate (default 4).</source>
        <translation>Drehrate beim Einlernen (Vorgabe 4).</translation>
    </message>
    <message>
        <source>deg/s</source>
        <translation>Grad/s</translation>
    </message>
    <message>
        <source>sift (default), orb or akaze.</source>
        <translation>sift (Vorgabe), orb oder akaze.</translation>
    </message>
    <message>
        <source>type</source>
        <translation>typ</translation>
    </message>
    <message>
        <source>Seed of the odometry noise (default 1).</source>
        <translation>Startwert des Odometrierauschens (Vorgabe 1).</translation>
    </message>
    <message>
        <source>n</source>
        <translation>n</translation>
    </message>
    <message>
        <source>--features: expected sift, orb or akaze, got '%1'</source>
        <translation>--features: erwartet wird sift, orb oder akaze, erhalten: '%1'</translation>
    </message>
    <message>
        <source>saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <source>mvh (default: waypoints for mvh, mvh-disp and evh) or qvn (milestones every 0.8 s with KLT corners, corners rounded).</source>
        <translation>mvh (Vorgabe: Wegpunkte für mvh, mvh-disp und evh) oder qvn (Meilensteine alle 0,8 s mit KLT-Ecken, Ecken abgerundet).</translation>
    </message>
    <message>
        <source>method</source>
        <translation>Methode</translation>
    </message>
    <message>
        <source>--method: expected mvh or qvn, got '%1'</source>
        <translation>--method: erwartet wird mvh oder qvn, erhalten: '%1'</translation>
    </message>
    <message>
        <source>--out: %1</source>
        <translation>--out: %1</translation>
    </message>
    <message numerus="yes">
        <source>taught %n waypoint(s) (%1 intermediate, %2 stop, %3 final), %4 m, in %5 s of simulated time</source>
        <translation>
            <numerusform>%n Wegpunkt eingelernt (%1 Zwischenpunkte, %2 Halt, %3 Ziel), %4 m, in %5 s simulierter Zeit</numerusform>
            <numerusform>%n Wegpunkte eingelernt (%1 Zwischenpunkte, %2 Halt, %3 Ziel), %4 m, in %5 s simulierter Zeit</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>TeachMount</name>
    <message>
        <source>camera mount not estimated from %1 keyframes (%2 pairs): %3; the route keeps the camera's mount (pitch %4°, roll %5°, %6)</source>
        <translation>Kameramontage aus %1 Schlüsselbildern (%2 Paaren) nicht geschätzt: %3; die Route behält die Montage der Kamera (Neigung %4°, Rollen %5°, %6)</translation>
    </message>
    <message>
        <source>camera mount estimated from %1 keyframes: pitch %2°, roll %3° (±%4°; %5 turns, %6 travels, %7 constraints dropped)</source>
        <translation>Kameramontage aus %1 Schlüsselbildern geschätzt: Neigung %2°, Rollen %3° (±%4°; %5 Drehungen, %6 Fahrten, %7 Bedingungen verworfen)</translation>
    </message>
    <message>
        <source>the calibration's camera mount (pitch %1°, roll %2°) differs from the one the teaching run shows (pitch %3°, roll %4°) by %5°: the route keeps the calibration's; check camera_pitch_deg and camera_roll_deg</source>
        <translation>die Kameramontage der Kalibrierung (Neigung %1°, Rollen %2°) weicht von der der Lernfahrt (Neigung %3°, Rollen %4°) um %5° ab: die Route behält die der Kalibrierung; camera_pitch_deg und camera_roll_deg prüfen</translation>
    </message>
</context>
<context>
    <name>TelemetryCsv</name>
    <message>
        <source>%1: line 1: not a Retrace telemetry header</source>
        <translation>%1: Zeile 1: keine Kopfzeile einer Retrace-Telemetrie</translation>
    </message>
    <message>
        <source>%1: line %2: %3</source>
        <translation>%1: Zeile %2: %3</translation>
    </message>
    <message>
        <source>expected %1 columns, got %2</source>
        <translation>erwartet werden %1 Spalten, erhalten: %2</translation>
    </message>
    <message>
        <source>state: unknown state '%1'</source>
        <translation>state: unbekannter Zustand '%1'</translation>
    </message>
    <message>
        <source>a number could not be read</source>
        <translation>eine Zahl konnte nicht gelesen werden</translation>
    </message>
    <message>
        <source>%1: cannot be written: %2; the partial file was removed</source>
        <translation>%1: kann nicht geschrieben werden: %2; die unvollständige Datei wurde entfernt</translation>
    </message>
</context>
<context>
    <name>TextureGenerator</name>
    <message>
        <source>%1: cannot read the image: %2</source>
        <translation>%1: das Bild kann nicht gelesen werden: %2</translation>
    </message>
</context>
<context>
    <name>TrialPool</name>
    <message>
        <source>elapsed %1</source>
        <translation>vergangen %1</translation>
    </message>
    <message>
        <source>ETA %1</source>
        <translation>Restzeit %1</translation>
    </message>
    <message>
        <source>%1: %2/%3 trials done, %4 elapsed</source>
        <translation>%1: %2/%3 Durchläufe fertig, %4 vergangen</translation>
    </message>
</context>
<context>
    <name>Unseen</name>
    <message>
        <source>MVH in %1 generated buildings (run seed %2): each taught once by the scripted operator at 10 cm/s, replayed in the teaching conditions and under changed ones (exposure gain ×0.5–1.5, boxes moved or added, more people). Success: the replay finished with every waypoint within 17 cm (|lateral| and |forward|).</source>
        <translation>MVH in %1 generierten Gebäuden (Lauf-Seed %2): jedes einmal vom Skript-Bediener mit 10 cm/s eingelernt, unter den Einlernbedingungen und unter veränderten wiedergegeben (Belichtungsverstärkung ×0,5–1,5, Kisten verschoben oder hinzugefügt, mehr Personen). Erfolg: die Wiedergabe endete mit jedem Wegpunkt innerhalb von 17 cm (|seitlich| und |vorwärts|).</translation>
    </message>
    <message>
        <source>Taught conditions: %1 of %2 within 17 cm (%3 %), %4 within 10 cm (%5 %). Changed conditions: %6 within 17 cm (%7 %).</source>
        <translation>Einlernbedingungen: %1 von %2 innerhalb von 17 cm (%3 %), %4 innerhalb von 10 cm (%5 %). Veränderte Bedingungen: %6 innerhalb von 17 cm (%7 %).</translation>
    </message>
</context>
<context>
    <name>VideoFileCamera</name>
    <message>
        <source>%1: no such file</source>
        <translation>%1: keine solche Datei</translation>
    </message>
    <message>
        <source>%1: not a readable video: %2</source>
        <translation>%1: kein lesbares Video: %2</translation>
    </message>
    <message>
        <source>%1: not a readable video file</source>
        <translation>%1: keine lesbare Videodatei</translation>
    </message>
    <message>
        <source>%1: frame %2 cannot be decoded: %3</source>
        <translation>%1: Bild %2 kann nicht dekodiert werden: %3</translation>
    </message>
    <message>
        <source>%1: truncated or corrupt: the video ended after %2 of its %3 frames</source>
        <translation>%1: abgeschnitten oder beschädigt: das Video endete nach %2 von %3 Bildern</translation>
    </message>
</context>
<context>
    <name>ViewWarnings</name>
    <message>
        <source>Waypoint %1 sees only %2 features (a blank wall?): the replay cannot find it by sight and will drive to it on odometry. Stop earlier, while the view is richer, face something with texture, or add a waypoint before it.</source>
        <translation>Wegpunkt %1 sieht nur %2 Merkmale (eine leere Wand?): die Wiedergabe kann ihn nicht mit der Kamera finden und fährt auf Odometrie zu ihm. Früher anhalten, solange die Sicht reicher ist, auf etwas mit Struktur blicken oder davor einen Wegpunkt einfügen.</translation>
    </message>
    <message>
        <source>Waypoint %1 looks like waypoint %2 (%3 matches): the replay may take one for the other. Face something that tells them apart, or add a waypoint between them.</source>
        <translation>Wegpunkt %1 sieht aus wie Wegpunkt %2 (%3 Übereinstimmungen): die Wiedergabe kann den einen für den anderen halten. Auf etwas blicken, das sie unterscheidet, oder einen Wegpunkt dazwischen einfügen.</translation>
    </message>
</context>
<context>
    <name>WheelTravelFilter</name>
    <message>
        <source>implausible encoder reading %1 %2: the wheels would have moved %3 m and %4 m in %5 s, faster than %6 m/s; not integrated</source>
        <translation>unplausibler Encoderwert %1 %2: die Räder hätten sich in %5 s um %3 m und %4 m bewegt, schneller als %6 m/s; nicht integriert</translation>
    </message>
</context>
<context>
    <name>WorldCommand</name>
    <message>
        <source>The world file or builtin:NAME (check).</source>
        <translation>Die Weltdatei oder builtin:NAME (check).</translation>
    </message>
    <message>
        <source>list takes no argument</source>
        <translation>list nimmt kein Argument</translation>
    </message>
    <message>
        <source>unexpected argument '%1'</source>
        <translation>unerwartetes Argument '%1'</translation>
    </message>
    <message>
        <source>give the world once, as argument or with --world</source>
        <translation>die Welt nur einmal angeben, als Argument oder mit --world</translation>
    </message>
    <message>
        <source>%1 needs a world: FILE or builtin:NAME</source>
        <translation>%1 braucht eine Welt: DATEI oder builtin:NAME</translation>
    </message>
    <message>
        <source>world: %1 (%2)</source>
        <translation>Welt: %1 (%2)</translation>
    </message>
    <message>
        <source>walls: %1, boxes: %2, actors: %3, doors: %4, markers: %5, lighting keys: %6</source>
        <translation>Wände: %1, Kisten: %2, Akteure: %3, Türen: %4, Marker: %5, Lichtstützpunkte: %6</translation>
    </message>
    <message>
        <source>route: %1 m, waypoints: %2, start (%3, %4) heading %5 deg</source>
        <translation>Route: %1 m, Wegpunkte: %2, Start (%3, %4) Richtung %5 Grad</translation>
    </message>
    <message>
        <source>route: none</source>
        <translation>Route: keine</translation>
    </message>
    <message>
        <source>bounding box: x %1 .. %2 m, z %3 .. %4 m (%5 x %6 m)</source>
        <translation>Begrenzungsrahmen: x %1 .. %2 m, z %3 .. %4 m (%5 x %6 m)</translation>
    </message>
    <message>
        <source>camera: %1x%2 px, %3 x %4 deg; ceiling %5 m</source>
        <translation>Kamera: %1x%2 px, %3 x %4 Grad; Decke %5 m</translation>
    </message>
    <message>
        <source> (route %1 m, waypoints: %2)</source>
        <translation> (Route %1 m, Wegpunkte: %2)</translation>
    </message>
    <message>
        <source>map needs --out FILE.png</source>
        <translation>map braucht --out DATEI.png</translation>
    </message>
    <message>
        <source>%1: the map is written as PNG; name it *.png</source>
        <translation>%1: die Karte wird als PNG geschrieben; bitte *.png benennen</translation>
    </message>
    <message>
        <source>the map would be %1x%2 px (at most %3 on a side); lower --scale-px-per-m</source>
        <translation>die Karte wäre %1x%2 px groß (höchstens %3 je Seite); --scale-px-per-m verringern</translation>
    </message>
    <message>
        <source>could not encode the map as PNG</source>
        <translation>die Karte konnte nicht als PNG kodiert werden</translation>
    </message>
    <message>
        <source>wrote %1 (%2x%3 px)</source>
        <translation>%1 geschrieben (%2x%3 px)</translation>
    </message>
    <message>
        <source>The world: FILE or builtin:NAME.</source>
        <translation>Die Welt: DATEI oder builtin:NAME.</translation>
    </message>
    <message>
        <source>world</source>
        <translation>Welt</translation>
    </message>
    <message>
        <source>file</source>
        <translation>Datei</translation>
    </message>
    <message>
        <source>Pixels per metre of the map (default 40).</source>
        <translation>Pixel pro Meter der Karte (Vorgabe 40).</translation>
    </message>
    <message>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <source>Check a world file, list the built-in worlds, draw a map of a world or generate a random one.</source>
        <translation>Eine Weltdatei prüfen, die eingebauten Welten auflisten, eine Karte einer Welt zeichnen oder eine zufällige erzeugen.</translation>
    </message>
    <message>
        <source>check FILE|builtin:NAME: validate and summarise a world; list: the built-in worlds; map: draw a top-down map; generate: a random building with a route (--seed, --out).</source>
        <translation>check DATEI|builtin:NAME: eine Welt prüfen und zusammenfassen; list: die eingebauten Welten; map: eine Draufsicht zeichnen; generate: ein zufälliges Gebäude mit einer Route (--seed, --out).</translation>
    </message>
    <message>
        <source>give an action: check, list, map or generate</source>
        <translation>eine Aktion angeben: check, list, map oder generate</translation>
    </message>
    <message>
        <source>generate takes no argument</source>
        <translation>generate nimmt kein Argument</translation>
    </message>
    <message>
        <source>unknown action '%1' (expected check, list, map or generate)</source>
        <translation>unbekannte Aktion '%1' (erwartet: check, list, map oder generate)</translation>
    </message>
    <message>
        <source>generate needs --out FILE.json</source>
        <translation>generate braucht --out DATEI.json</translation>
    </message>
    <message>
        <source>generate needs --seed N</source>
        <translation>generate braucht --seed N</translation>
    </message>
    <message>
        <source>wrote %1: %2</source>
        <translation>%1 geschrieben: %2</translation>
    </message>
    <message>
        <source>%1 turns, %2 walls, %3 doors, %4 boxes, %5 people; camera pitch %6 deg, roll %7 deg, k1 %8</source>
        <translation>%1 Kurven, %2 Wände, %3 Türen, %4 Kisten, %5 Personen; Kamera-Nickwinkel %6°, Rollwinkel %7°, k1 %8</translation>
    </message>
    <message>
        <source>Where to write the map (PNG) or the generated world (JSON).</source>
        <translation>Wohin die Karte (PNG) oder die erzeugte Welt (JSON) geschrieben wird.</translation>
    </message>
    <message>
        <source>generate: the world's seed (0 to 4294967295).</source>
        <translation>generate: der Seed der Welt (0 bis 4294967295).</translation>
    </message>
    <message>
        <source>generate: the folder of the wall photos (default: opencv-doc's examples).</source>
        <translation>generate: der Ordner der Wandfotos (Standard: die Beispiele von opencv-doc).</translation>
    </message>
    <message>
        <source>dir</source>
        <translation>Ordner</translation>
    </message>
</context>
<context>
    <name>WorldGenerator</name>
    <message>
        <source>%1: no such photo (scripts/install-deps.sh installs opencv-doc's photos)</source>
        <translation>%1: kein solches Foto (scripts/install-deps.sh installiert die Fotos von opencv-doc)</translation>
    </message>
</context>
<context>
    <name>WorldLoader</name>
    <message>
        <source>must not be empty</source>
        <translation>darf nicht leer sein</translation>
    </message>
    <message>
        <source>repeat_of is allowed on a wall's texture only</source>
        <translation>repeat_of ist nur bei der Textur einer Wand erlaubt</translation>
    </message>
    <message>
        <source>a texture with repeat_of takes no other key (it is a copy of the other wall's texture)</source>
        <translation>eine Textur mit repeat_of nimmt keinen weiteren Schlüssel (sie ist eine Kopie der Textur der anderen Wand)</translation>
    </message>
    <message>
        <source>unknown texture kind "%1" (expected one of: %2)</source>
        <translation>unbekannte Texturart "%1" (erwartet wird eine von: %2)</translation>
    </message>
    <message>
        <source>path is only for textures of kind "image"</source>
        <translation>path gibt es nur für Texturen der Art "image"</translation>
    </message>
    <message>
        <source>image file %1 does not exist</source>
        <translation>Bilddatei %1 existiert nicht</translation>
    </message>
    <message>
        <source>%1 m is not below the ceiling (%2 m)</source>
        <translation>%1 m liegt nicht unter der Decke (%2 m)</translation>
    </message>
    <message>
        <source>%1 m is above the ceiling (%2 m)</source>
        <translation>%1 m liegt über der Decke (%2 m)</translation>
    </message>
    <message>
        <source>the wall has no length (to equals from)</source>
        <translation>die Wand hat keine Länge (to gleich from)</translation>
    </message>
    <message>
        <source>wall %1 does not exist (the world has %2 walls)</source>
        <translation>Wand %1 existiert nicht (die Welt hat %2 Wände)</translation>
    </message>
    <message>
        <source>a wall cannot repeat its own texture</source>
        <translation>eine Wand kann nicht ihre eigene Textur wiederholen</translation>
    </message>
    <message>
        <source>wall %1 itself repeats wall %2; name wall %2 here (no chains of repeat_of)</source>
        <translation>Wand %1 wiederholt selbst Wand %2; hier Wand %2 angeben (keine Ketten von repeat_of)</translation>
    </message>
    <message>
        <source>unknown actor kind "%1" (expected: person)</source>
        <translation>unbekannte Akteurart "%1" (erwartet: person)</translation>
    </message>
    <message>
        <source>expected at least one point</source>
        <translation>erwartet wird mindestens ein Punkt</translation>
    </message>
    <message>
        <source>the door (from %1 m to %2 m along the wall) does not fit in wall %3, which is %4 m long</source>
        <translation>die Tür (von %1 m bis %2 m entlang der Wand) passt nicht in Wand %3, die %4 m lang ist</translation>
    </message>
    <message>
        <source>%1 m is higher than wall %2 (%3 m)</source>
        <translation>%1 m ist höher als Wand %2 (%3 m)</translation>
    </message>
    <message>
        <source>the door overlaps doors[%1] on wall %2</source>
        <translation>die Tür überlappt doors[%1] an Wand %2</translation>
    </message>
    <message>
        <source>times must increase: %1 s is not after the previous key's %2 s</source>
        <translation>Zeiten müssen zunehmen: %1 s liegt nicht nach den %2 s des vorherigen Stützpunkts</translation>
    </message>
    <message>
        <source>the first waypoint is the start position</source>
        <translation>der erste Wegpunkt ist die Startposition</translation>
    </message>
    <message>
        <source>repeats the previous waypoint</source>
        <translation>wiederholt den vorherigen Wegpunkt</translation>
    </message>
    <message>
        <source>expected at least one waypoint</source>
        <translation>erwartet wird mindestens ein Wegpunkt</translation>
    </message>
    <message>
        <source>no built-in world of this name (there are: %1)</source>
        <translation>keine eingebaute Welt dieses Namens (vorhanden sind: %1)</translation>
    </message>
    <message>
        <source>no such file</source>
        <translation>keine solche Datei</translation>
    </message>
    <message>
        <source>%1 elements, more than a world may have (at most %2; see "Limits" in docs/world-format.md)</source>
        <translation>%1 Elemente, mehr als eine Welt haben darf (höchstens %2; siehe "Limits" in docs/world-format.md)</translation>
    </message>
    <message>
        <source>more textures of kind "image" than a world may have (at most %1; see "Limits" in docs/world-format.md)</source>
        <translation>mehr Texturen der Art "image", als eine Welt haben darf (höchstens %1; siehe "Limits" in docs/world-format.md)</translation>
    </message>
    <message>
        <source>%1 is not an image file that can be read: %2</source>
        <translation>%1 ist keine lesbare Bilddatei: %2</translation>
    </message>
</context>
<context>
    <name>WriteFailure</name>
    <message>
        <source>disk full</source>
        <translation>Datenträger voll</translation>
    </message>
    <message>
        <source>the data could not be written</source>
        <translation>die Daten konnten nicht geschrieben werden</translation>
    </message>
</context>
<context>
    <name>retrace::sim::SimRobot</name>
    <message>
        <source>collision with %1 at (%2, %3)</source>
        <translation>Kollision mit %1 bei (%2, %3)</translation>
    </message>
    <message>
        <source>link to the simulated robot lost</source>
        <translation>Verbindung zum simulierten Roboter verloren</translation>
    </message>
</context>
<context>
    <name>retrace::sim::SimRobotLink</name>
    <message>
        <source>the simulation behind %1 is gone</source>
        <translation>die Simulation hinter %1 ist nicht mehr vorhanden</translation>
    </message>
</context>
<context>
    <name>retrace::ui::CalibrationCapturePage</name>
    <message>
        <source>Capture views of the board</source>
        <translation>Ansichten des Bretts aufnehmen</translation>
    </message>
    <message>
        <source>Show the whole chessboard at different places, distances and tilts; capture a view whenever its corners are drawn. Fill the coverage map.</source>
        <translation>Das ganze Schachbrett an verschiedenen Stellen, in verschiedenen Abständen und Neigungen zeigen; eine Ansicht aufnehmen, sobald ihre Ecken eingezeichnet sind. Die Abdeckungskarte füllen.</translation>
    </message>
    <message>
        <source>Waiting for the camera…</source>
        <translation>Warte auf die Kamera…</translation>
    </message>
    <message>
        <source>&amp;Capture view</source>
        <translation>Ansicht &amp;aufnehmen</translation>
    </message>
    <message>
        <source>Coverage</source>
        <translation>Abdeckung</translation>
    </message>
    <message>
        <source>Next &amp;image</source>
        <translation>Nächstes &amp;Bild</translation>
    </message>
    <message>
        <source>Skip this frame of the recording</source>
        <translation>Dieses Bild der Aufnahme überspringen</translation>
    </message>
    <message>
        <source>Capture &amp;all images</source>
        <translation>&amp;Alle Bilder erfassen</translation>
    </message>
    <message>
        <source>Capture this and every remaining frame that shows the board</source>
        <translation>Dieses und jedes weitere Bild erfassen, das das Brett zeigt</translation>
    </message>
</context>
<context>
    <name>retrace::ui::CalibrationResultPage</name>
    <message>
        <source>Calibration result</source>
        <translation>Kalibrierergebnis</translation>
    </message>
    <message>
        <source>View</source>
        <translation>Ansicht</translation>
    </message>
    <message>
        <source>Error (px)</source>
        <translation>Fehler (px)</translation>
    </message>
    <message>
        <source>&amp;Save and attach to the camera</source>
        <translation>&amp;Speichern und der Kamera zuordnen</translation>
    </message>
    <message>
        <source>Calibration file:</source>
        <translation>Kalibrierdatei:</translation>
    </message>
    <message>
        <source>The calibration failed: %1</source>
        <translation>Die Kalibrierung ist fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>RMS reprojection error %1 px over %2 views (%3×%4)
fx %5 px, fy %6 px, cx %7 px, cy %8 px</source>
        <translation>RMS-Rückprojektionsfehler %1 px über %2 Ansichten (%3×%4)
fx %5 px, fy %6 px, cx %7 px, cy %8 px</translation>
    </message>
    <message>
        <source>bad view</source>
        <translation>schlechte Ansicht</translation>
    </message>
    <message>
        <source>Saved. The camera is now %1</source>
        <translation>Gespeichert. Die Kamera ist jetzt %1</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>Nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>Good: below 0.5 px RMS, over many views that cover the image at different tilts.</source>
        <translation>Gut: unter 0.5 px RMS, über viele Ansichten, die das Bild in verschiedenen Neigungen abdecken.</translation>
    </message>
    <message numerus="yes">
        <source>%n view(s), covering %1% of the image, the board's tilt differing by up to %2°.</source>
        <translation>
            <numerusform>%n Ansicht, deckt %1 % des Bildes ab, Neigung des Bretts bis zu %2° verschieden.</numerusform>
            <numerusform>%n Ansichten, decken %1 % des Bildes ab, Neigung des Bretts bis zu %2° verschieden.</numerusform>
        </translation>
    </message>
    <message>
        <source>&lt;b&gt;Good:&lt;/b&gt; %1</source>
        <translation>&lt;b&gt;Gut:&lt;/b&gt; %1</translation>
    </message>
    <message numerus="yes">
        <source>%n view(s) flagged bad below: capturing them again may lower the error.</source>
        <translation>
            <numerusform>%n Ansicht ist unten als schlecht markiert: sie erneut zu erfassen kann den Fehler senken.</numerusform>
            <numerusform>%n Ansichten sind unten als schlecht markiert: sie erneut zu erfassen kann den Fehler senken.</numerusform>
        </translation>
    </message>
    <message>
        <source>&lt;b&gt;Do not trust this calibration yet:&lt;/b&gt; %1</source>
        <translation>&lt;b&gt;Dieser Kalibrierung noch nicht trauen:&lt;/b&gt; %1</translation>
    </message>
    <message>
        <source>The RMS reprojection error is %1 px (below 0.5 px is good): drop the bad views or capture sharper ones.</source>
        <translation>Der RMS-Rückprojektionsfehler beträgt %1 px (unter 0.5 px ist gut): verwerfen Sie die schlechten Ansichten oder erfassen Sie schärfere.</translation>
    </message>
    <message>
        <source>Go back and capture more views.</source>
        <translation>Gehen Sie zurück und erfassen Sie weitere Ansichten.</translation>
    </message>
</context>
<context>
    <name>retrace::ui::CalibrationWizard</name>
    <message>
        <source>Calibrate the camera</source>
        <translation>Kamera kalibrieren</translation>
    </message>
    <message>
        <source>Hold the %1×%2 board in front of the camera.</source>
        <translation>Das %1×%2-Brett vor die Kamera halten.</translation>
    </message>
    <message>
        <source>Board found: capture this view.</source>
        <translation>Brett gefunden: diese Ansicht aufnehmen.</translation>
    </message>
    <message>
        <source>No board in view. Show the whole board, tilted a little.</source>
        <translation>Kein Brett im Bild. Das ganze Brett zeigen, leicht geneigt.</translation>
    </message>
    <message>
        <source>The board is not in view: nothing captured.</source>
        <translation>Das Brett ist nicht im Bild: nichts aufgenommen.</translation>
    </message>
    <message>
        <source>view %1</source>
        <translation>Ansicht %1</translation>
    </message>
    <message>
        <source>The board was lost in this frame: nothing captured.</source>
        <translation>Das Brett ging in diesem Bild verloren: nichts aufgenommen.</translation>
    </message>
    <message numerus="yes">
        <source>%n view(s) captured; %1% of the image covered.</source>
        <translation>
            <numerusform>%n Ansicht aufgenommen; %1 % des Bildes abgedeckt.</numerusform>
            <numerusform>%n Ansichten aufgenommen; %1 % des Bildes abgedeckt.</numerusform>
        </translation>
    </message>
    <message>
        <source>There is no calibration to save yet.</source>
        <translation>Es gibt noch keine Kalibrierung zum Speichern.</translation>
    </message>
    <message>
        <source>Step through the recording: capture each view that shows the whole %1×%2 board.</source>
        <translation>Gehen Sie die Aufnahme Bild für Bild durch: erfassen Sie jede Ansicht, die das ganze %1×%2-Brett zeigt.</translation>
    </message>
    <message numerus="yes">
        <source>The recording has no more frames; %n view(s) captured.</source>
        <translation>
            <numerusform>Die Aufnahme hat keine weiteren Bilder; %n Ansicht erfasst.</numerusform>
            <numerusform>Die Aufnahme hat keine weiteren Bilder; %n Ansichten erfasst.</numerusform>
        </translation>
    </message>
    <message>
        <source>Image %1 of %2: </source>
        <translation>Bild %1 von %2: </translation>
    </message>
    <message>
        <source>Frame %1: </source>
        <translation>Bild %1: </translation>
    </message>
    <message>
        <source>no board in this frame; go on to the next one.</source>
        <translation>kein Brett in diesem Bild; weiter zum nächsten.</translation>
    </message>
    <message>
        <source>this frame is view %1 already.</source>
        <translation>dieses Bild ist bereits Ansicht %1.</translation>
    </message>
    <message>
        <source>This frame is view %1 already: nothing captured. Wait for a new frame.</source>
        <translation>Dieses Bild ist bereits Ansicht %1: nichts erfasst. Warten Sie auf ein neues Bild.</translation>
    </message>
    <message numerus="yes">
        <source>Captured %n view(s) from the rest of the recording; </source>
        <translation>
            <numerusform>%n Ansicht aus dem Rest der Aufnahme erfasst; </numerusform>
            <numerusform>%n Ansichten aus dem Rest der Aufnahme erfasst; </numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n view(s) in all, %1% of the image covered.</source>
        <translation>
            <numerusform>%n Ansicht insgesamt, %1 % des Bildes abgedeckt.</numerusform>
            <numerusform>%n Ansichten insgesamt, %1 % des Bildes abgedeckt.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>retrace::ui::ConnectionDialog</name>
    <message>
        <source>Connect</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <source>World file…</source>
        <translation>Weltdatei…</translation>
    </message>
    <message>
        <source>Known schemes: %1</source>
        <translation>Bekannte Schemata: %1</translation>
    </message>
    <message>
        <source>Simulated world:</source>
        <translation>Simulierte Welt:</translation>
    </message>
    <message>
        <source>Robot:</source>
        <translation>Roboter:</translation>
    </message>
    <message>
        <source>Camera:</source>
        <translation>Kamera:</translation>
    </message>
    <message>
        <source>World file</source>
        <translation>Weltdatei</translation>
    </message>
    <message>
        <source>Worlds (*.json);;All files (*)</source>
        <translation>Welten (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Use sim: for both to drive the simulated world. A real robot (%1) needs a real camera (device:, file:, images:); docs/hardware.md explains the URIs and the wiring. OK opens the robot and the camera once to check them.</source>
        <translation>Verwenden Sie sim: für beide, um die simulierte Welt zu fahren. Ein echter Roboter (%1) braucht eine echte Kamera (device:, file:, images:); docs/hardware.md erklärt die URIs und die Verkabelung. OK öffnet Roboter und Kamera einmal, um sie zu prüfen.</translation>
    </message>
    <message>
        <source>Not connected: %1</source>
        <translation>Nicht verbunden: %1</translation>
    </message>
    <message>
        <source>Not connected (robot %1, camera %2): %3</source>
        <translation>Nicht verbunden (Roboter %1, Kamera %2): %3</translation>
    </message>
</context>
<context>
    <name>retrace::ui::CoverageMapView</name>
    <message>
        <source>Where the board's corners have been captured: cover the whole image, edges and corners included.</source>
        <translation>Wo die Ecken des Bretts aufgenommen wurden: das ganze Bild abdecken, Ränder und Ecken eingeschlossen.</translation>
    </message>
    <message numerus="yes">
        <source>%1% covered, %n view(s)</source>
        <translation>
            <numerusform>%1 % abgedeckt, %n Ansicht</numerusform>
            <numerusform>%1 % abgedeckt, %n Ansichten</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>retrace::ui::DeleteWaypointCommand</name>
    <message>
        <source>Delete waypoint %1</source>
        <translation>Wegpunkt %1 löschen</translation>
    </message>
</context>
<context>
    <name>retrace::ui::EditWaypointCommand</name>
    <message>
        <source>Make waypoint %1 %2</source>
        <translation>Wegpunkt %1 zu %2 machen</translation>
    </message>
    <message>
        <source>Edit the notes of waypoint %1</source>
        <translation>Notizen von Wegpunkt %1 bearbeiten</translation>
    </message>
</context>
<context>
    <name>retrace::ui::Gamepad</name>
    <message>
        <source>No gamepad (SDL: %1)</source>
        <translation>Kein Gamepad (SDL: %1)</translation>
    </message>
    <message>
        <source>No gamepad</source>
        <translation>Kein Gamepad</translation>
    </message>
    <message>
        <source>Gamepad: %1</source>
        <translation>Gamepad: %1</translation>
    </message>
    <message>
        <source>unnamed gamepad</source>
        <translation>unbenanntes Gamepad</translation>
    </message>
</context>
<context>
    <name>retrace::ui::GamepadSettingsDialog</name>
    <message>
        <source>Gamepad</source>
        <translation>Gamepad</translation>
    </message>
    <message>
        <source>Deflections below this fraction of the full range count as centred (stop).</source>
        <translation>Ausschläge unter diesem Anteil des vollen Bereichs gelten als Mitte (Halt).</translation>
    </message>
    <message>
        <source>Invert</source>
        <translation>Umkehren</translation>
    </message>
    <message>
        <source>Deadzone:</source>
        <translation>Totzone:</translation>
    </message>
    <message>
        <source>Forward speed:</source>
        <translation>Vorwärtsgeschwindigkeit:</translation>
    </message>
    <message>
        <source>Turn:</source>
        <translation>Drehung:</translation>
    </message>
    <message>
        <source>No gamepad</source>
        <translation>Kein Gamepad</translation>
    </message>
    <message>
        <source>%1: forward %2, turn %3 (with the saved mapping)</source>
        <translation>%1: vorwärts %2, Drehung %3 (mit der gespeicherten Belegung)</translation>
    </message>
</context>
<context>
    <name>retrace::ui::InsertWaypointCommand</name>
    <message>
        <source>Insert waypoint %1</source>
        <translation>Wegpunkt %1 einfügen</translation>
    </message>
</context>
<context>
    <name>retrace::ui::JoystickPad</name>
    <message>
        <source>Drag to drive; let go to stop.</source>
        <translation>Ziehen zum Fahren; loslassen zum Anhalten.</translation>
    </message>
</context>
<context>
    <name>retrace::ui::MainWindow</name>
    <message>
        <source>Retrace</source>
        <translation>Retrace</translation>
    </message>
    <message>
        <source>Teach</source>
        <translation>Einlernen</translation>
    </message>
    <message>
        <source>Route</source>
        <translation>Route</translation>
    </message>
    <message>
        <source>Replay</source>
        <translation>Wiedergabe</translation>
    </message>
    <message>
        <source>Release stop</source>
        <translation>Not-Halt lösen</translation>
    </message>
    <message>
        <source>EMERGENCY STOP (Space / Esc)</source>
        <translation>NOT-HALT (Leertaste / Esc)</translation>
    </message>
    <message>
        <source>The demo route could not be taught: %1</source>
        <translation>Die Demo-Route konnte nicht eingelernt werden: %1</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;Connect…</source>
        <translation>&amp;Verbinden…</translation>
    </message>
    <message>
        <source>Ctrl+K</source>
        <translation>Ctrl+K</translation>
    </message>
    <message>
        <source>&amp;Open route…</source>
        <translation>Route ö&amp;ffnen…</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Speichern</translation>
    </message>
    <message>
        <source>Save &amp;as…</source>
        <translation>Speichern &amp;unter…</translation>
    </message>
    <message>
        <source>&amp;Recent routes</source>
        <translation>&amp;Zuletzt geöffnete Routen</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederherstellen</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Teach</source>
        <translation>&amp;Einlernen</translation>
    </message>
    <message>
        <source>Ctrl+1</source>
        <translation>Ctrl+1</translation>
    </message>
    <message>
        <source>&amp;Route</source>
        <translation>&amp;Route</translation>
    </message>
    <message>
        <source>Ctrl+2</source>
        <translation>Ctrl+2</translation>
    </message>
    <message>
        <source>Re&amp;play</source>
        <translation>&amp;Wiedergabe</translation>
    </message>
    <message>
        <source>Ctrl+3</source>
        <translation>Ctrl+3</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Sprache</translation>
    </message>
    <message>
        <source>System default</source>
        <translation>Systemvorgabe</translation>
    </message>
    <message>
        <source>The language changes when Retrace starts again.</source>
        <translation>Die Sprache wechselt beim nächsten Start von Retrace.</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;About Retrace</source>
        <translation>Über &amp;Retrace</translation>
    </message>
    <message>
        <source>About Retrace</source>
        <translation>Über Retrace</translation>
    </message>
    <message>
        <source>&lt;b&gt;Retrace %1&lt;/b&gt;&lt;p&gt;Visual teach-and-replay navigation for mobile robots by multi-waypoint visual homing.&lt;/p&gt;</source>
        <translation>&lt;b&gt;Retrace %1&lt;/b&gt;&lt;p&gt;Visuelle Teach-and-Replay-Navigation für mobile Roboter durch visuelles Homing über mehrere Wegpunkte.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Teaching the demo route of %1 with the scripted operator (once; it is kept for the next start)…</source>
        <translation>Die Demo-Route von %1 wird mit dem geskripteten Bediener eingelernt (einmalig; sie bleibt für den nächsten Start erhalten)…</translation>
    </message>
    <message>
        <source>Cannot open the route: %1</source>
        <translation>Die Route kann nicht geöffnet werden: %1</translation>
    </message>
    <message>
        <source>Stop released: the robot may move again (Resume continues a replay).</source>
        <translation>Not-Halt gelöst: der Roboter darf sich wieder bewegen (Fortsetzen setzt eine Wiedergabe fort).</translation>
    </message>
    <message>
        <source>Save the taught route</source>
        <translation>Die eingelernte Route speichern</translation>
    </message>
    <message>
        <source>Routes (*.retrace)</source>
        <translation>Routen (*.retrace)</translation>
    </message>
    <message>
        <source>Recover the route?</source>
        <translation>Route wiederherstellen?</translation>
    </message>
    <message>
        <source>Teaching a route was interrupted. Recover the waypoints taught so far?</source>
        <translation>Das Einlernen einer Route wurde unterbrochen. Die bisher eingelernten Wegpunkte wiederherstellen?</translation>
    </message>
    <message>
        <source>Save the recovered route</source>
        <translation>Die wiederhergestellte Route speichern</translation>
    </message>
    <message>
        <source>Not recovered</source>
        <translation>Nicht wiederhergestellt</translation>
    </message>
    <message>
        <source>Cannot connect</source>
        <translation>Verbindung nicht möglich</translation>
    </message>
    <message>
        <source>No such world: %1</source>
        <translation>Keine solche Welt: %1</translation>
    </message>
    <message>
        <source>Connected to %1</source>
        <translation>Verbunden mit %1</translation>
    </message>
    <message>
        <source>Open a route folder (NAME.retrace)</source>
        <translation>Einen Routenordner öffnen (NAME.retrace)</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <source>Save the route as</source>
        <translation>Route speichern unter</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>E&amp;xtras</translation>
    </message>
    <message>
        <source>&amp;Calibrate camera…</source>
        <translation>Kamera &amp;kalibrieren…</translation>
    </message>
    <message>
        <source>Camera calibrated: %1</source>
        <translation>Kamera kalibriert: %1</translation>
    </message>
    <message>
        <source>Open past &amp;replay…</source>
        <translation>Frühere &amp;Wiedergabe öffnen…</translation>
    </message>
    <message>
        <source>Retrace – %1[*]</source>
        <translation>Retrace – %1[*]</translation>
    </message>
    <message>
        <source>Ctrl+Shift+Z</source>
        <translation>Ctrl+Shift+Z</translation>
    </message>
    <message>
        <source>the open route has unsaved changes</source>
        <translation>die geöffnete Route hat ungespeicherte Änderungen</translation>
    </message>
    <message>
        <source>Not saved</source>
        <translation>Nicht gespeichert</translation>
    </message>
    <message>
        <source>The taught route was not saved: %1</source>
        <translation>Die eingelernte Route wurde nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>Replay ended.</source>
        <translation>Wiedergabe beendet.</translation>
    </message>
    <message>
        <source>Teaching the demo route: %1 of %2 waypoints driven</source>
        <translation>Die Demo-Route wird eingelernt: %1 von %2 Wegpunkten gefahren</translation>
    </message>
    <message>
        <source>Emergency stop: the robot is stopped. Press Release stop before it may move again.</source>
        <translation>Not-Halt: der Roboter steht. Drücken Sie „Not-Halt lösen“, bevor er wieder fahren darf.</translation>
    </message>
    <message>
        <source>Refused</source>
        <translation>Abgelehnt</translation>
    </message>
    <message>
        <source>EMERGENCY STOP (Esc; Space types while the robot is still)</source>
        <translation>NOT-HALT (Esc; Leertaste tippt, solange der Roboter steht)</translation>
    </message>
    <message>
        <source>A replay is commanding the robot: stop it in the Replay mode to drive or teach.</source>
        <translation>Eine Wiedergabe steuert den Roboter: beenden Sie sie im Modus Wiedergabe, um zu fahren oder einzulernen.</translation>
    </message>
    <message>
        <source>Start teaching</source>
        <translation>Einlernen starten</translation>
    </message>
    <message>
        <source>Cannot teach</source>
        <translation>Einlernen nicht möglich</translation>
    </message>
    <message>
        <source>No robot is connected for teaching (robot %1, camera %2).</source>
        <translation>Für das Einlernen ist kein Roboter verbunden (Roboter %1, Kamera %2).</translation>
    </message>
    <message>
        <source>Cannot open the route</source>
        <translation>Die Route kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>The route %1 cannot be opened:
%2</source>
        <translation>Die Route %1 kann nicht geöffnet werden:
%2</translation>
    </message>
    <message>
        <source>The interrupted route was not saved to %1: %2</source>
        <translation>Die unterbrochene Route wurde nicht nach %1 gespeichert: %2</translation>
    </message>
    <message>
        <source>The route %1 was not saved: %2
The copy on disk is unchanged.</source>
        <translation>Die Route %1 wurde nicht gespeichert: %2
Die Kopie auf der Festplatte ist unverändert.</translation>
    </message>
    <message>
        <source>The route was not saved as %1: %2</source>
        <translation>Die Route wurde nicht als %1 gespeichert: %2</translation>
    </message>
    <message numerus="yes">
        <source>Route saved: %n waypoint(s) in %1</source>
        <translation>
            <numerusform>Route gespeichert: %n Wegpunkt in %1</numerusform>
            <numerusform>Route gespeichert: %n Wegpunkte in %1</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>retrace::ui::MoveWaypointCommand</name>
    <message>
        <source>Move waypoint %1 to %2</source>
        <translation>Wegpunkt %1 nach %2 verschieben</translation>
    </message>
</context>
<context>
    <name>retrace::ui::PastReplayDialog</name>
    <message>
        <source>%1: cannot read it: %2</source>
        <translation>%1: nicht lesbar: %2</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Replay of %1 (%2), %3</source>
        <translation>Wiedergabe von %1 (%2), %3</translation>
    </message>
    <message>
        <source>Open a past replay (the folder with report.json and telemetry.csv)</source>
        <translation>Frühere Wiedergabe öffnen (der Ordner mit report.json und telemetry.csv)</translation>
    </message>
    <message>
        <source>Cannot open the replay</source>
        <translation>Die Wiedergabe kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>%1: not valid JSON at line %2, column %3: %4</source>
        <translation>%1: kein gültiges JSON in Zeile %2, Spalte %3: %4</translation>
    </message>
</context>
<context>
    <name>retrace::ui::RenameRouteCommand</name>
    <message>
        <source>Rename the route to %1</source>
        <translation>Route in %1 umbenennen</translation>
    </message>
</context>
<context>
    <name>retrace::ui::ReplayModeWidget</name>
    <message>
        <source>No route</source>
        <translation>Keine Route</translation>
    </message>
    <message>
        <source>Open route…</source>
        <translation>Route öffnen…</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Stopp</translation>
    </message>
    <message>
        <source>Route:</source>
        <translation>Route:</translation>
    </message>
    <message>
        <source>Method:</source>
        <translation>Methode:</translation>
    </message>
    <message>
        <source>Max speed:</source>
        <translation>Höchstgeschwindigkeit:</translation>
    </message>
    <message>
        <source>Ready</source>
        <translation>Bereit</translation>
    </message>
    <message>
        <source>%v of %m waypoints</source>
        <translation>%v von %m Wegpunkten</translation>
    </message>
    <message>
        <source>The camera view beside the target reference appears here.</source>
        <translation>Hier erscheint das Kamerabild neben dem Referenzbild des Ziels.</translation>
    </message>
    <message>
        <source>Cannot replay: %1</source>
        <translation>Wiedergabe nicht möglich: %1</translation>
    </message>
    <message>
        <source>Ready to replay</source>
        <translation>Bereit zur Wiedergabe</translation>
    </message>
    <message>
        <source>Starting…</source>
        <translation>Startet…</translation>
    </message>
    <message>
        <source>Arrived at waypoint %1 of %2</source>
        <translation>Wegpunkt %1 von %2 erreicht</translation>
    </message>
    <message>
        <source>Searching for waypoint %1 of %2</source>
        <translation>Suche Wegpunkt %1 von %2</translation>
    </message>
    <message>
        <source>Approaching waypoint %1 of %2</source>
        <translation>Nähere mich Wegpunkt %1 von %2</translation>
    </message>
    <message>
        <source>Aligning heading at waypoint %1 of %2</source>
        <translation>Richte die Richtung an Wegpunkt %1 von %2 aus</translation>
    </message>
    <message>
        <source>Arrived: route finished</source>
        <translation>Angekommen: Route beendet</translation>
    </message>
    <message>
        <source>Lost at waypoint %1</source>
        <translation>Verloren bei Wegpunkt %1</translation>
    </message>
    <message>
        <source>Stopped</source>
        <translation>Angehalten</translation>
    </message>
    <message>
        <source>Paused: the robot is stopped</source>
        <translation>Pausiert: der Roboter steht</translation>
    </message>
    <message>
        <source>Emergency stop: the robot is stopped (Resume continues)</source>
        <translation>Not-Halt: der Roboter steht (Fortsetzen setzt fort)</translation>
    </message>
    <message>
        <source>Route finished</source>
        <translation>Route beendet</translation>
    </message>
    <message>
        <source>Lost (%1)</source>
        <translation>Verloren (%1)</translation>
    </message>
    <message>
        <source>Saved in %1</source>
        <translation>Gespeichert in %1</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Fortsetzen</translation>
    </message>
    <message>
        <source>Paused: %1</source>
        <translation>Angehalten: %1</translation>
    </message>
    <message>
        <source>&lt;b&gt;Paused:&lt;/b&gt; %1. The robot is stopped. Resume goes on towards the same waypoint once the robot answers again.</source>
        <translation>&lt;b&gt;Angehalten:&lt;/b&gt; %1. Der Roboter steht. Fortsetzen fährt zum selben Wegpunkt weiter, sobald der Roboter wieder antwortet.</translation>
    </message>
    <message>
        <source>Cannot start</source>
        <translation>Start nicht möglich</translation>
    </message>
    <message>
        <source>Lost at milestone %1</source>
        <translation>Verloren bei Meilenstein %1</translation>
    </message>
    <message>
        <source>Following the funnel lane to milestone %1 of %2</source>
        <translation>Folge der Trichterspur zu Meilenstein %1 von %2</translation>
    </message>
    <message>
        <source>Cannot replay</source>
        <translation>Wiedergabe nicht möglich</translation>
    </message>
    <message>
        <source>Cannot replay %1: %2</source>
        <translation>%1 kann nicht wiedergegeben werden: %2</translation>
    </message>
    <message>
        <source>taught %v of %m</source>
        <translation>eingelernt %v von %m</translation>
    </message>
    <message>
        <source>Stopped by the operator</source>
        <translation>Vom Bediener angehalten</translation>
    </message>
    <message numerus="yes">
        <source>%1 (%n waypoint(s))</source>
        <translation>
            <numerusform>%1 (%n Wegpunkt)</numerusform>
            <numerusform>%1 (%n Wegpunkte)</numerusform>
        </translation>
    </message>
    <message>
        <source>Driving to waypoint %1 of %2 on the taught odometry (too few features in view)</source>
        <translation>Fahre auf der eingelernten Odometrie zu Wegpunkt %1 von %2 (zu wenige Merkmale in Sicht)</translation>
    </message>
    <message>
        <source>Going back to where waypoint %1 was last seen</source>
        <translation>Fahre zurück, wo Wegpunkt %1 zuletzt gesehen wurde</translation>
    </message>
</context>
<context>
    <name>retrace::ui::ReplayWorker</name>
    <message>
        <source>the application quit during the replay</source>
        <translation>die Anwendung wurde während der Wiedergabe beendet</translation>
    </message>
</context>
<context>
    <name>retrace::ui::RetakeSource</name>
    <message>
        <source>No camera frame from the robot yet: connect it in the Teach mode first.</source>
        <translation>Noch kein Kamerabild vom Roboter: Verbinden Sie ihn zuerst im Einlernmodus.</translation>
    </message>
    <message>
        <source>The robot's camera failed: %1</source>
        <translation>Die Kamera des Roboters ist ausgefallen: %1</translation>
    </message>
    <message>
        <source>No robot pose yet: connect the robot in the Teach mode first.</source>
        <translation>Noch keine Roboterpose: Verbinden Sie den Roboter zuerst im Einlernmodus.</translation>
    </message>
    <message>
        <source>The robot's camera gives %1x%2 images, but the route was taught at %3x%4.</source>
        <translation>Die Kamera des Roboters liefert %1x%2-Bilder, die Route wurde aber mit %3x%4 eingelernt.</translation>
    </message>
</context>
<context>
    <name>retrace::ui::RouteDocument</name>
    <message>
        <source>there is no waypoint %1</source>
        <translation>es gibt keinen Wegpunkt %1</translation>
    </message>
    <message>
        <source>%1 is not possible: %2</source>
        <translation>%1 ist nicht möglich: %2</translation>
    </message>
    <message>
        <source>no route is open</source>
        <translation>keine Route geöffnet</translation>
    </message>
    <message>
        <source>waypoint %1</source>
        <translation>Wegpunkt %1</translation>
    </message>
</context>
<context>
    <name>retrace::ui::RouteModeWidget</name>
    <message>
        <source>No route open. Teach one, or open one with File &gt; Open.</source>
        <translation>Keine Route geöffnet. Eine einlernen oder mit Datei &gt; Öffnen öffnen.</translation>
    </message>
    <message>
        <source>Select a waypoint to see its image and features.</source>
        <translation>Einen Wegpunkt wählen, um sein Bild und seine Merkmale zu sehen.</translation>
    </message>
    <message>
        <source>Waypoint %1 (%2), taught at %3 s; odometry x %4 m, z %5 m, heading %6°.</source>
        <translation>Wegpunkt %1 (%2), eingelernt bei %3 s; Odometrie x %4 m, z %5 m, Richtung %6°.</translation>
    </message>
    <message>
        <source>Route name</source>
        <translation>Routenname</translation>
    </message>
    <message>
        <source>Route:</source>
        <translation>Route:</translation>
    </message>
    <message>
        <source>Insert (retake here)</source>
        <translation>Einfügen (hier neu aufnehmen)</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <source>Move up</source>
        <translation>Nach oben</translation>
    </message>
    <message>
        <source>Ctrl+Up</source>
        <translation>Ctrl+Up</translation>
    </message>
    <message>
        <source>Move down</source>
        <translation>Nach unten</translation>
    </message>
    <message>
        <source>Ctrl+Down</source>
        <translation>Ctrl+Down</translation>
    </message>
    <message>
        <source>Make %1</source>
        <translation>Zu %1 machen</translation>
    </message>
    <message>
        <source>Notes about this waypoint (Enter to keep)</source>
        <translation>Notizen zu diesem Wegpunkt (Eingabe zum Übernehmen)</translation>
    </message>
    <message>
        <source>Kind:</source>
        <translation>Art:</translation>
    </message>
    <message>
        <source>Notes:</source>
        <translation>Notizen:</translation>
    </message>
    <message>
        <source>Checks before a replay:</source>
        <translation>Prüfungen vor einer Wiedergabe:</translation>
    </message>
    <message>
        <source>True pose x %1 m, z %2 m.</source>
        <translation>Wahre Pose x %1 m, z %2 m.</translation>
    </message>
    <message>
        <source>Insert the robot's current view after the selected waypoint</source>
        <translation>Die aktuelle Sicht des Roboters nach dem ausgewählten Wegpunkt einfügen</translation>
    </message>
    <message>
        <source>No route is open.</source>
        <translation>Keine Route geöffnet.</translation>
    </message>
    <message>
        <source>No robot to retake the image with.</source>
        <translation>Kein Roboter, mit dem das Bild neu aufgenommen werden kann.</translation>
    </message>
    <message>
        <source>Checking the route…</source>
        <translation>Route wird geprüft…</translation>
    </message>
    <message>
        <source>No problems found.</source>
        <translation>Keine Probleme gefunden.</translation>
    </message>
    <message numerus="yes">
        <source>%n waypoint(s) (%1 stop), %2 m taught</source>
        <translation>
            <numerusform>%n Wegpunkt (%1 Halt), %2 m eingelernt</numerusform>
            <numerusform>%n Wegpunkte (%1 Halt), %2 m eingelernt</numerusform>
        </translation>
    </message>
    <message>
        <source>camera %1×%2 px, mount %3</source>
        <translation>Kamera %1×%2 px, Montage %3</translation>
    </message>
</context>
<context>
    <name>retrace::ui::SafetySupervisor</name>
    <message>
        <source>%1 is refused: the emergency stop is latched. Press Release stop first, once the robot's way is clear.</source>
        <translation>%1 wird abgelehnt: der Not-Halt ist eingerastet. Drücken Sie zuerst „Not-Halt lösen“, sobald der Weg des Roboters frei ist.</translation>
    </message>
    <message>
        <source>%1 is refused: a replay is commanding the robot. Stop it in the Replay mode first.</source>
        <translation>%1 wird abgelehnt: eine Wiedergabe steuert den Roboter. Beenden Sie sie zuerst im Modus Wiedergabe.</translation>
    </message>
    <message>
        <source>%1 is refused: a route is being taught. Finish or discard it in the Teach mode first.</source>
        <translation>%1 wird abgelehnt: eine Route wird gerade eingelernt. Beenden oder verwerfen Sie sie zuerst im Modus Einlernen.</translation>
    </message>
</context>
<context>
    <name>retrace::ui::ScreenshotTour</name>
    <message>
        <source>cannot create the folder %1</source>
        <translation>der Ordner %1 kann nicht angelegt werden</translation>
    </message>
    <message>
        <source>a route to replay</source>
        <translation>eine Route zur Wiedergabe</translation>
    </message>
    <message>
        <source>gave up waiting for %1</source>
        <translation>Warten auf %1 aufgegeben</translation>
    </message>
    <message>
        <source>the live camera</source>
        <translation>das Live-Kamerabild</translation>
    </message>
    <message>
        <source>a captured reference</source>
        <translation>eine aufgenommene Referenz</translation>
    </message>
    <message>
        <source>cannot save teach.png</source>
        <translation>teach.png kann nicht gespeichert werden</translation>
    </message>
    <message>
        <source>the end of teaching</source>
        <translation>das Ende des Einlernens</translation>
    </message>
    <message>
        <source>cannot save route.png</source>
        <translation>route.png kann nicht gespeichert werden</translation>
    </message>
    <message>
        <source>replay telemetry</source>
        <translation>Wiedergabe-Telemetrie</translation>
    </message>
    <message>
        <source>wrote %1</source>
        <translation>%1 geschrieben</translation>
    </message>
    <message>
        <source>cannot save the replay screenshots</source>
        <translation>die Bildschirmfotos der Wiedergabe können nicht gespeichert werden</translation>
    </message>
</context>
<context>
    <name>retrace::ui::SimMapView</name>
    <message>
        <source>green: ground truth and trail · grey: odometry · blue: taught route</source>
        <translation>grün: Ground Truth und Spur · grau: Odometrie · blau: eingelernte Route</translation>
    </message>
    <message>
        <source>Waypoint %1 of %2</source>
        <translation>Wegpunkt %1 von %2</translation>
    </message>
</context>
<context>
    <name>retrace::ui::SpeedSpinBox</name>
    <message>
        <source> m/s</source>
        <translation> m/s</translation>
    </message>
    <message>
        <source>%1 m/s is refused: %2 is %3 to %4 m/s.</source>
        <translation>%1 m/s wird abgelehnt: %2 ist %3 bis %4 m/s.</translation>
    </message>
    <message>
        <source>%1's fixed speed</source>
        <translation>die feste Geschwindigkeit von %1</translation>
    </message>
    <message>
        <source>%1's maximal speed</source>
        <translation>die Höchstgeschwindigkeit von %1</translation>
    </message>
    <message>
        <source>The speed %1 drives at, %2 to %3 m/s</source>
        <translation>Die Geschwindigkeit, mit der %1 fährt, %2 bis %3 m/s</translation>
    </message>
    <message>
        <source>The most %1 may drive at, %2 to %3 m/s</source>
        <translation>Die höchste Geschwindigkeit für %1, %2 bis %3 m/s</translation>
    </message>
</context>
<context>
    <name>retrace::ui::StatusPanel</name>
    <message>
        <source>Robot: not connected</source>
        <translation>Roboter: nicht verbunden</translation>
    </message>
    <message>
        <source>Homing loop: –</source>
        <translation>Homing-Schleife: –</translation>
    </message>
    <message>
        <source>Robot: %1 connected</source>
        <translation>Roboter: %1 verbunden</translation>
    </message>
    <message>
        <source>, battery %1 %</source>
        <translation>, Akku %1 %</translation>
    </message>
    <message>
        <source>, EMERGENCY STOP</source>
        <translation>, NOT-HALT</translation>
    </message>
    <message>
        <source>Homing loop: %1 Hz</source>
        <translation>Homing-Schleife: %1 Hz</translation>
    </message>
    <message>
        <source>Sim %1 s · %2</source>
        <translation>Sim %1 s · %2</translation>
    </message>
    <message>
        <source>Connected %1 s · %2</source>
        <translation>Verbunden %1 s · %2</translation>
    </message>
    <message>
        <source>Camera: not connected</source>
        <translation>Kamera: nicht verbunden</translation>
    </message>
    <message>
        <source>Robot: %1, link lost</source>
        <translation>Roboter: %1, Verbindung verloren</translation>
    </message>
    <message>
        <source>Robot: %1, waiting for the link</source>
        <translation>Roboter: %1, wartet auf die Verbindung</translation>
    </message>
    <message>
        <source>Camera: %1, no frames since connecting (%2 s)</source>
        <translation>Kamera: %1, keine Bilder seit dem Verbinden (%2 s)</translation>
    </message>
    <message>
        <source>Camera: %1, no frames for %2 s</source>
        <translation>Kamera: %1, seit %2 s keine Bilder</translation>
    </message>
    <message>
        <source>Camera: %1</source>
        <translation>Kamera: %1</translation>
    </message>
    <message>
        <source>, %1×%2</source>
        <translation>, %1×%2</translation>
    </message>
    <message>
        <source> at %1 fps</source>
        <translation> mit %1 fps</translation>
    </message>
    <message>
        <source>Camera: %1, %2×%3</source>
        <translation>Kamera: %1, %2×%3</translation>
    </message>
    <message>
        <source>Robot: not connected: %1</source>
        <translation>Roboter: nicht verbunden: %1</translation>
    </message>
</context>
<context>
    <name>retrace::ui::TeachModeWidget</name>
    <message>
        <source>Connecting to the camera…</source>
        <translation>Verbinde mit der Kamera…</translation>
    </message>
    <message>
        <source>The current reference appears when teaching starts.</source>
        <translation>Die aktuelle Referenz erscheint, wenn das Einlernen beginnt.</translation>
    </message>
    <message>
        <source>Matches with the reference: –</source>
        <translation>Matches mit der Referenz: –</translation>
    </message>
    <message>
        <source>Drive to the start of the route, then press Start teaching.</source>
        <translation>Zum Start der Route fahren, dann Einlernen starten drücken.</translation>
    </message>
    <message>
        <source>Speed limit: %1 m/s</source>
        <translation>Geschwindigkeitsgrenze: %1 m/s</translation>
    </message>
    <message>
        <source>Turn limit: %1 deg/s</source>
        <translation>Drehgrenze: %1 Grad/s</translation>
    </message>
    <message>
        <source>Start teaching</source>
        <translation>Einlernen starten</translation>
    </message>
    <message>
        <source>Mark waypoint</source>
        <translation>Wegpunkt setzen</translation>
    </message>
    <message>
        <source>The robot stops here; its view becomes a stop waypoint (turn after it).</source>
        <translation>Der Roboter hält hier; seine Ansicht wird ein Halte-Wegpunkt (danach drehen).</translation>
    </message>
    <message>
        <source>Finish</source>
        <translation>Fertig</translation>
    </message>
    <message>
        <source>Discard</source>
        <translation>Verwerfen</translation>
    </message>
    <message>
        <source>Live camera</source>
        <translation>Live-Kamera</translation>
    </message>
    <message>
        <source>Current reference</source>
        <translation>Aktuelle Referenz</translation>
    </message>
    <message>
        <source>Captured references</source>
        <translation>Aufgenommene Referenzen</translation>
    </message>
    <message>
        <source>Matches with the reference: %1</source>
        <translation>Matches mit der Referenz: %1</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>Waypoint %1 captured (%2).</source>
        <translation>Wegpunkt %1 aufgenommen (%2).</translation>
    </message>
    <message>
        <source>Teaching: drive the route; Mark waypoint where the robot must stop and turn; Finish at its end.</source>
        <translation>Einlernen: die Route abfahren; Wegpunkt setzen, wo der Roboter anhalten und drehen muss; am Ende Fertig.</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>Nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>No camera: %1</source>
        <translation>Keine Kamera: %1</translation>
    </message>
    <message>
        <source>Gamepad…</source>
        <translation>Gamepad…</translation>
    </message>
    <message>
        <source>Deadzone and axis mapping of the gamepad</source>
        <translation>Totzone und Achsenbelegung des Gamepads</translation>
    </message>
    <message>
        <source>Drive (joystick, gamepad, arrows or WASD, Shift: fast)</source>
        <translation>Fahren (Joystick, Gamepad, Pfeile oder WASD, Umschalt: schnell)</translation>
    </message>
    <message>
        <source>Discard the route?</source>
        <translation>Route verwerfen?</translation>
    </message>
    <message numerus="yes">
        <source>Discard the route being taught? Its %n waypoint(s) will be lost.</source>
        <translation>
            <numerusform>Die gerade eingelernte Route verwerfen? Ihr %n Wegpunkt geht verloren.</numerusform>
            <numerusform>Die gerade eingelernte Route verwerfen? Ihre %n Wegpunkte gehen verloren.</numerusform>
        </translation>
    </message>
    <message>
        <source>The route was discarded. Press Start teaching to begin again.</source>
        <translation>Die Route wurde verworfen. Drücken Sie „Einlernen starten“, um neu zu beginnen.</translation>
    </message>
    <message>
        <source>Driving</source>
        <translation>Fahren</translation>
    </message>
    <message numerus="yes">
        <source>Saved %n waypoint(s) to %1.</source>
        <translation>
            <numerusform>%n Wegpunkt in %1 gespeichert.</numerusform>
            <numerusform>%n Wegpunkte in %1 gespeichert.</numerusform>
        </translation>
    </message>
    <message>
        <source>Warning: %1</source>
        <translation>Warnung: %1</translation>
    </message>
</context>
<context>
    <name>retrace::ui::TeachWorker</name>
    <message>
        <source>nothing taught yet: drive the robot first</source>
        <translation>noch nichts eingelernt: zuerst den Roboter fahren</translation>
    </message>
</context>
<context>
    <name>retrace::ui::TelemetryPlots</name>
    <message>
        <source>Matches and inliers</source>
        <translation>Matches und Inlier</translation>
    </message>
    <message>
        <source>count</source>
        <translation>Anzahl</translation>
    </message>
    <message>
        <source>Mean |Δv|</source>
        <translation>Mittleres |Δv|</translation>
    </message>
    <message>
        <source>px</source>
        <translation>px</translation>
    </message>
    <message>
        <source>φ, speed and turn rate</source>
        <translation>φ, Geschwindigkeit und Drehrate</translation>
    </message>
    <message>
        <source>matches</source>
        <translation>Matches</translation>
    </message>
    <message>
        <source>inliers</source>
        <translation>Inlier</translation>
    </message>
    <message>
        <source>mean |Δv|</source>
        <translation>mittleres |Δv|</translation>
    </message>
    <message>
        <source>arrival threshold</source>
        <translation>Ankunftsschwelle</translation>
    </message>
    <message>
        <source>arrival</source>
        <translation>Ankunft</translation>
    </message>
    <message>
        <source>φ (deg)</source>
        <translation>φ (Grad)</translation>
    </message>
    <message>
        <source>speed (cm/s)</source>
        <translation>Geschwindigkeit (cm/s)</translation>
    </message>
    <message>
        <source>turn rate (deg/s)</source>
        <translation>Drehrate (Grad/s)</translation>
    </message>
    <message>
        <source>t (s)</source>
        <translation>t (s)</translation>
    </message>
    <message>
        <source>cm/s, °/s</source>
        <translation>cm/s, °/s</translation>
    </message>
</context>
<context>
    <name>retrace::ui::WaypointList</name>
    <message>
        <source>Intermediate</source>
        <translation>Zwischenpunkt</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Halt</translation>
    </message>
    <message>
        <source>Final</source>
        <translation>Ziel</translation>
    </message>
    <message>
        <source>%1  %2
x %3 m, z %4 m, %5°</source>
        <translation>%1  %2
x %3 m, z %4 m, %5°</translation>
    </message>
</context>
</TS>
