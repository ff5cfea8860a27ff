<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de">
<context>
    <name>Arguments</name>
    <message>
        <source>--%1: expected a number from %2 to %3, got &apos;%4&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--%1 is required</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>BenchCommand</name>
    <message>
        <source>ms per rendered camera frame at 320x240 and 640x480 along the route</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time a part of Retrace on one thread (median and spread).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The world file or builtin:NAME (default: the benchmark&apos;s).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Number of timed samples per configuration (default 200).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>give one benchmark: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown benchmark &apos;%1&apos;; the benchmarks are: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--frames: expected a whole number, got &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--world: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>benchmark %1, world %2, one thread</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>configuration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>median_ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>p10_ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>p90_ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mad_ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>max_ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cpu_median_ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>setup_ms</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>CalibrateCommand</name>
    <message>
        <source>Calibrate a camera from chessboard images and write an OpenCV calibration file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The chessboard images: a pattern such as &apos;DIR/left*.jpg&apos; (quote it) or a folder.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pattern</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Inner corners of the board, COLUMNSxROWS (default 9x6).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>WxH</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Side of one square in metres (default 0.025).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>metres</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keep fx = fy (OpenCV&apos;s CALIB_FIX_ASPECT_RATIO).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The calibration file to write (YAML).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unexpected argument &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--board: expected inner corners as COLUMNSxROWS (e.g. 9x6), got &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--images: no image matches &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>board found in %1 of %2 images</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>  %1: no board</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>  %1: %2 px%3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>  (bad view: much worse than the others)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>image %1×%2, fx %3 px, fy %4 px, cx %5 px, cy %6 px</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>distortion %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RMS reprojection error %1 px</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>wrote %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Collision</name>
    <message>
        <source>wall %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>door %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>box %1</source>
        <translation type="unfinished"></translation>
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
        <source>Language of messages: en, de or zh_TW (default: the system&apos;s).</source>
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
        <source>Run &apos;retrace help SUBCOMMAND&apos; for the options of one.</source>
        <translation>&apos;retrace help UNTERBEFEHL&apos; zeigt dessen Optionen.</translation>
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
        <source>unknown subcommand &apos;%1&apos;; run &apos;retrace --help&apos; for the list</source>
        <translation>unbekannter Unterbefehl &apos;%1&apos;; &apos;retrace --help&apos; zeigt die Liste</translation>
    </message>
</context>
<context>
    <name>DriveCommand</name>
    <message>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>collision</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>wheel drop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stall</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>link lost</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mode lost</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drive a robot at a constant speed for a few seconds and print its odometry (a smoke test of the link).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The robot URI, e.g. create2:/dev/ttyUSB0, kobuki:/dev/ttyUSB0 or arduino:/dev/ttyACM0?ticks_per_m=1000&amp;base_m=0.3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Forward speed, m/s (default 0.1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Turn rate, degrees/s, &gt; 0 turns right (default 0).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How long to drive, s (default 2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fault: %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>limit: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the robot on %1 does not answer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>interrupted: stopping</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stopped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>t=%1 s x=%2 m z=%3 m heading=%4 deg v=%5 m/s w=%6 deg/s</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>EmulateCommand</name>
    <message>
        <source>Run a robot&apos;s firmware emulator on a pseudo-terminal and print its path.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>create2, kobuki or arduino.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start at this world&apos;s route start (FILE or builtin:NAME).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Also make this symlink to the pty, a path that stays the same.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start with faults switched on: a comma-separated list of silence, garbage, bad-checksum, bump, wheel-drop.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>give one protocol: create2, kobuki or arduino</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown protocol &apos;%1&apos; (known: create2, kobuki, arduino)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--fault: unknown fault &apos;%1&apos; (known: silence, garbage, bad-checksum, bump, wheel-drop)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>try: retrace drive --robot %1:%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>truth: x=%1 m z=%2 m heading=%3 deg</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>FirmwareEmulator</name>
    <message>
        <source>openpty failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot make the link %1 to %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>MotionEstimator</name>
    <message>
        <source>too few matches for the epipolar geometry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>too few matches agree with one epipolar geometry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the epipolar geometry could not be estimated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the baseline is too short for a direction (the views differ by a rotation only)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the images (or the camera) differ in size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the feature sets are of different types</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>MvhParameters</name>
    <message>
        <source>%1: expected a number, got &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown parameter &apos;%1&apos; (known: %2)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>PortsCommand</name>
    <message>
        <source>List the serial ports a robot can be plugged into.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ports takes no argument</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no serial ports found (pseudo-terminals from `retrace emulate` are not listed; use their /dev/pts/N path)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>RenderCommand</name>
    <message>
        <source>Render what the simulated camera sees at a pose.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The world file or builtin:NAME (required).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The camera pose X,Z,HEADING in metres and degrees (heading 0 looks along +z, 90 along +x; required).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated time in seconds: moves people, opens doors, sets the exposure gain and the noise (default 0).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Image width in pixels (default: the world camera&apos;s; give --height too).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Image height in pixels (with --width).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Render without sensor noise.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write a colour image (default: the world camera&apos;s setting).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The image file to write (.png, .jpg, .pgm; required).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unexpected argument &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--pose: expected X,Z,HEADING (three numbers), got &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--width and --height go together</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--width and --height must be whole numbers</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--out: cannot write images of type &apos;%1&apos; (use .png, .jpg or .pgm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--world: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot encode the image as %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2x%3 at (%4 m, %5 m, %6°), t = %7 s</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ReplayCommand</name>
    <message>
        <source>Replay a taught route in the simulator and report the waypoint errors.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>World file or builtin:NAME (default: the route&apos;s world).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>world</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Route folder (NAME.retrace).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>route</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mvh (default) or mvh-disp.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>method</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Maximal replay speed (default 0.5).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>m/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start pose (default: where the route was taught from).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x,z,heading</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Seed of the odometry and sensor noise (default 1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>n</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Folder for report.json and telemetry.csv.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>dir</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set an MVH parameter, e.g. arrival_dv_px=4 (repeatable).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>name=value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unexpected argument &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--method: expected mvh or mvh-disp, got &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--param: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--start: expected X,Z,HEADING in metres and degrees, got &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--world is required: the route names no world</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--out: cannot create the folder %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>success</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>duration %1 s, distance %2 m, collisions %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>waypoint %1 (%2): not reached</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>waypoint %1 (%2): lateral %3 cm, forward %4 cm, heading %5 deg, at %6 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>waypoint %1 (%2): reached at %3 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>wrote %1 and %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ReplayOfflineCommand</name>
    <message>
        <source>Run the homing core over a recorded dataset without driving; write its telemetry.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recorded dataset folder (docs/dataset-format.md).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>dir</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Route folder (NAME.retrace).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>route</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mvh (default) or mvh-disp.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>method</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Accept a dataset camera of another resolution or calibration.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Folder for telemetry.csv and arrivals.csv.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unexpected argument &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--method: expected mvh or mvh-disp, got &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the dataset holds no frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--out: cannot create the folder %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>arrived at waypoint %1 at frame %2 (%3 s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of %2 frames processed, final state %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>wrote %1 and %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>RobotFactory</name>
    <message>
        <source>sim: takes no path, got &apos;%1&apos; in &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;%1&apos; needs a simulated world, and none is loaded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;%1&apos; names no serial port (e.g. %2:/dev/ttyUSB0)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;%1&apos; needs %2 (e.g. arduino:/dev/ttyACM0?ticks_per_m=1000&amp;base_m=0.3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>bad value &apos;%1&apos; for %2 in &apos;%3&apos; (expected a number)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1=%2 is out of range in &apos;%3&apos; (expected %4 to %5)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>bad value &apos;%1&apos; for %2 in &apos;%3&apos; (expected a whole number)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown key &apos;%1&apos; for %2: (known: %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a robot URI (expected scheme:path?key=value, e.g. sim: or create2:/dev/ttyUSB0)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>bad robot scheme &apos;%1&apos; in &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>bad query item &apos;%1&apos; in &apos;%2&apos; (expected key=value)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>key &apos;%1&apos; given twice in &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown robot scheme &apos;%1&apos; (known: %2)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>RouteCommand</name>
    <message>
        <source>Check a route folder (route check R) or list its waypoints (route info R).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>check: validate the route and print a summary; info: list the waypoints.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The route folder (NAME.retrace).</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>expected &apos;check ROUTE&apos; or &apos;info ROUTE&apos;, got %n argument(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>unknown action &apos;%1&apos;; expected check or info</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>note: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>route:         %1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>created:       %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>camera:        %1x%2 px, fx %3 px, fy %4 px, cx %5 px, cy %6 px, k1 %7, k2 %8</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>features:      %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>world:         %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>teaching:      %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>waypoints:     %1 (%2 intermediate, %3 stop, %4 final)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>taught length: %1 m (odometry), over %2 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>feature cache: empty (%1; built on first use)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>feature cache: %1 of %2 images (%3; parameters: %4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>notes:         %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>warning: the route has no final waypoint; a replay will not align the heading at its end</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%1: %n waypoint(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>odometry %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>truth %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>t %1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>poses are (x_m, z_m, heading_deg)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>RouteJournal</name>
    <message>
        <source>the journal is already open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>already exists; recover or discard it first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot create: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the journal is not open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the image cannot be encoded as PNG</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot write: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no such waypoint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot remove %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot remove: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>recovered %n waypoint(s) from the autosave %1</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
</context>
<context>
    <name>RouteJson</name>
    <message>
        <source>null</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a boolean (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a number (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a string (&quot;%1&quot;)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>an array</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>an object</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>nothing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown key (allowed here: %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>required key is missing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a number, got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected an integer, got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a string, got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected an object, got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected %1, got %2: waypoints must be listed in order with indices 0, 1, 2, ...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected &quot;intermediate&quot;, &quot;stop&quot; or &quot;final&quot;, got &quot;%1&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a relative path inside the route folder, got &quot;%1&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be a finite number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the image is empty</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected an 8-bit grey or BGR image, got %1 channel(s) of %2 bits</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the image is %1x%2 but the camera is %3x%4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not valid JSON at line %1, column %2 (byte %3 of %4): %5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a JSON object</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected &quot;%1&quot;, got &quot;%2&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>version %1 is not supported; this build reads version %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected an ISO 8601 date and time such as &quot;2024-05-01T12:00:00Z&quot;, got &quot;%1&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected &quot;sift&quot;, &quot;orb&quot; or &quot;akaze&quot;, got &quot;%1&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected an array, got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the route has no name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not a valid date and time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the resolution %1x%2 is not positive</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be positive, got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a number, string or boolean, got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the route has no waypoints</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>only the last waypoint (%1) may be &quot;final&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a time of 0 s or later, got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 s is earlier than the %2 s of waypoint %3; timestamps must not decrease</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>RouteStorage</name>
    <message>
        <source>the route is missing and its backup %1 from an interrupted save cannot be moved back: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: recovered the last good copy from the backup of an interrupted save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the route folder does not exist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (a backup exists: %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (an unfinished save left %1, which is not a complete route)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not a folder; a route is a NAME.retrace folder with route.json and images/</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: ignored %2, left by an interrupted save; the next save removes it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the file does not exist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot be read: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the image file &quot;%1&quot; does not exist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not a readable image (%1 bytes; expected a PNG file)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot save: the folder %1 does not exist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot save: a file of that name is in the way</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot remove %1, left by an interrupted save: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot remove %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>; the previous copy is unchanged</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot create the temporary folder: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot find a free temporary folder name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot create: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot link or copy %1 here: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the image cannot be encoded as PNG</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot write: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot move the previous copy aside to %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot move the new copy %1 into place: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>; the previous copy is in %1 (%2) and the next load moves it back</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot remove the previous copy %1: %2; the next save removes it</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>SimTeach</name>
    <message>
        <source>%1: the world has no route to teach</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the camera did not open: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the camera gave no frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>teaching stopped: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>teaching did not finish within %1 s of simulated time</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>TeachCommand</name>
    <message>
        <source>Teach a simulated world&apos;s route with the scripted operator and save it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>World file or builtin:NAME.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>world</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Route folder to write (NAME.retrace).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>route</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Teaching speed (default 0.1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>m/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Teaching turn rate (default 4).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>deg/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sift (default), orb or akaze.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>type</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Seed of the odometry noise (default 1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>n</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unexpected argument &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--features: expected sift, orb or akaze, got &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--out: the folder %1 does not exist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>taught %1 waypoints (%2 intermediate, %3 stop, %4 final), %5 m, in %6 s of simulated time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>saved %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>TextureGenerator</name>
    <message>
        <source>%1: cannot read the image</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>WorldCommand</name>
    <message>
        <source>Check a world file, list the built-in worlds or draw a map of a world.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>check FILE|builtin:NAME: validate and summarise a world; list: the built-in worlds; map: draw a top-down map.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The world file or builtin:NAME (check).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>give an action: check, list or map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>list takes no argument</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown action &apos;%1&apos; (expected check, list or map)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unexpected argument &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>give the world once, as argument or with --world</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 needs a world: FILE or builtin:NAME</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>world: %1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>walls: %1, boxes: %2, actors: %3, doors: %4, markers: %5, lighting keys: %6</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>route: %1 m, waypoints: %2, start (%3, %4) heading %5 deg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>route: none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>bounding box: x %1 .. %2 m, z %3 .. %4 m (%5 x %6 m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>camera: %1x%2 px, %3 x %4 deg; ceiling %5 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (route %1 m, waypoints: %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>map needs --out FILE.png</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the map is written as PNG; name it *.png</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--scale-px-per-m: expected a number from %1 to %2 (got &apos;%3&apos;)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the map would be %1x%2 px (at most %3 on a side); lower --scale-px-per-m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>could not encode the map as PNG</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot write: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>wrote %1 (%2x%3 px)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The world: FILE or builtin:NAME.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>world</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Where to write the map (PNG).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pixels per metre of the map (default 40).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>N</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>WorldLoader</name>
    <message>
        <source>null</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>true or false</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a string</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>an array</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>an object</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>nothing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a number, got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a finite number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be positive (got %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be at most %1 (got %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must not be negative (got %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be between %1 and %2 (got %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be greater than %1 and less than %2 (got %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a whole number, got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a whole number (got %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a string, got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected true or false, got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected an array of %1 numbers</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected an array, got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected an object, got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown key (expected one of: %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>required key is missing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must not be empty</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>required key is missing; a world file starts with &quot;format&quot;: &quot;retrace-world&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected &quot;retrace-world&quot; (got &quot;%1&quot;)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>version %1 is not supported (this Retrace reads version %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>repeat_of is allowed on a wall&apos;s texture only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a texture with repeat_of takes no other key (it is a copy of the other wall&apos;s texture)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown texture kind &quot;%1&quot; (expected one of: %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>path is only for textures of kind &quot;image&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>image file %1 does not exist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>image file %1 is not a readable file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is not an image file that can be read</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 m is not below the ceiling (%2 m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 m is above the ceiling (%2 m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the wall has no length (to equals from)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>wall %1 does not exist (the world has %2 walls)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a wall cannot repeat its own texture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>wall %1 itself repeats wall %2; name wall %2 here (no chains of repeat_of)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown actor kind &quot;%1&quot; (expected: person)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected at least one point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the door (from %1 m to %2 m along the wall) does not fit in wall %3, which is %4 m long</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 m is higher than wall %2 (%3 m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the door overlaps doors[%1] on wall %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>times must increase: %1 s is not after the previous key&apos;s %2 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the first waypoint is the start position</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>repeats the previous waypoint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected at least one waypoint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>invalid JSON at offset %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a JSON object at the top level</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no built-in world of this name (there are: %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no such file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not a file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the file is too large for a world (%1 bytes; at most %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot read: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>cv</name>
    <message>
        <source>%1: no such file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot be read</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: not a readable image</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>homing</name>
    <message>
        <source>the camera did not open: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the camera gave no frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>lost at waypoint %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>collision: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>timed out after %1 s at waypoint %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>retrace::app::MatchCommand</name>
    <message>
        <source>Match two images: matches, inliers, direction φ, yaw, mean |Δu| and |Δv|.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The current view (camera 1), an image file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The reference view (camera 2), the same size. φ &gt; 0: B was taken to the right of A.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>OpenCV calibration file (camera_matrix, distortion_coefficients, image_width, image_height). Without it a nominal camera is assumed: 62.2° horizontal field of view, square pixels, centred.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Feature type: sift (default), orb or akaze.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>type</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write both images side by side with the matches drawn (inliers green, outliers red) to this PNG file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Print a JSON object instead of text.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expects two image files, A and B (got %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--features: unknown feature type &apos;%1&apos; (use sift, orb or akaze)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is %2×%3 but %4 is %5×%6: the two images must have the same size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--camera: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--camera: %1 is calibrated for %2×%3 images but the images are %4×%5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--out: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (fx %2 px, fy %3 px, cx %4 px, cy %5 px)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>nominal, assumed because no --camera was given: %1° horizontal field of view across %2 px (fx = fy = %3 px, centred); φ and yaw are approximate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>valid</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>retrace::calibration</name>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot be written: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>retrace::calibration::ChessboardCalibrator</name>
    <message>
        <source>%1: not an 8-bit grey or colour image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2×%3 pixels, but the first view has %4×%5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot be read as an image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the board was found in %1 of %2 views; at least 3 are needed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the calibration failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the calibration failed: the solution is not finite</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>retrace::dataset</name>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1:1: the header must be &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1:%2: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected %1 values, got %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>value %1 &apos;%2&apos; is not a number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the time goes backwards</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: no such folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected seq,t_s,file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>seq and t_s must be numbers</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a file name in images/</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frames must be in order of time and sequence number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot be written: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not JSON: %1 at byte %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;format&apos; must be &quot;%1&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;version&apos; %1 is not supported (expected %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;camera.%1&apos; is missing or not a number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;camera&apos; must have a positive size</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>retrace::dataset::Dataset</name>
    <message>
        <source>%1: no frame %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: missing or not a readable image</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>retrace::dataset::DatasetRecorder</name>
    <message>
        <source>%1: the recorder is already recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: already holds a dataset; choose an empty folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot create the folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot be written: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: writing failed (%2); the recording stopped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the recording reached its limit of %2 bytes (as on a full disk); it stopped after %3 frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: writing failed (%2); the recording stopped after %3 frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: frame %2 cannot be encoded: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot be written (%2); the recording stopped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1; the recording stopped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: writing failed (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1; the recording is incomplete</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>retrace::hw</name>
    <message>
        <source>%1: &apos;%2&apos; must be a positive number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: not a camera URI (expected %2:...)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: unknown option &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the simulated camera needs a simulation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: names no %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>file or folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: a device camera needs a clock</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: unknown camera scheme &apos;%2&apos; (known: %3)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>retrace::hw::CameraWatchdog</name>
    <message>
        <source>%1: reopened</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: reopening failed: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>camera %1 delivers again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>camera %1 stopped delivering frames %2 s ago; reopening it</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>retrace::hw::DeviceCamera</name>
    <message>
        <source>camera %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>camera %1: cannot be opened (no such V4L2 device, or busy)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>camera %1: asked %2×%3 at %4 fps, granted %5×%6 at %7 fps</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>retrace::hw::ImageSequenceCamera</name>
    <message>
        <source>%1: no such folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the folder holds no images</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1:%2: expected &apos;NAME T_S&apos; or &apos;T_S&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1:%2: more times than the %3 images</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1:%2: names &apos;%3&apos;, but image %4 is &apos;%5&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1:%2: the time %3 s does not increase</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2 times for %3 images</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: not a readable 8-bit grey or colour image; skipped</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>retrace::hw::VideoFileCamera</name>
    <message>
        <source>%1: no such file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: not a readable video: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: not a readable video file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: frame %2 cannot be decoded: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: truncated or corrupt: the video ended after %2 of its %3 frames</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>retrace::hw::serial::ArduinoDialect</name>
    <message>
        <source>arduino: v=%1 m/s, w=%2 deg/s needs a wheel faster than max_wheel_mps=%3; both wheels scaled down</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no reply within %1 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unexpected reply &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the firmware answered &apos;Invalid Command&apos; (is it ros_arduino_bridge?)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>implausible encoder jump %1 %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>retrace::hw::serial::Create2Dialect</name>
    <message>
        <source>create2: v=%1 m/s, w=%2 deg/s needs a wheel faster than %3 mm/s; both wheels scaled down</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 bad checksums, %2 bytes skipped so far</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>create2: both wheels dropped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>create2: left wheel dropped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>create2: right wheel dropped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>create2: front bumper pressed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>create2: left bumper pressed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>create2: right bumper pressed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>create2: the robot left Safe mode (OI mode %1: cliff, wheel drop or charger)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>create2: the robot does not enter Safe mode (OI mode %1)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>retrace::hw::serial::KobukiDialect</name>
    <message>
        <source>kobuki: v=%1 m/s, w=%2 deg/s needs a wheel faster than %3 mm/s; both wheels scaled down</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 bad checksums, %2 bytes skipped so far</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>kobuki: left wheel dropped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>kobuki: right wheel dropped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>kobuki: centre bumper pressed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>kobuki: left bumper pressed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>kobuki: right bumper pressed</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>retrace::hw::serial::SerialRobot</name>
    <message>
        <source>cannot open %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no valid data from the robot on %1 for %2 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the serial link on %1 is gone: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the robot on %1 answers again; stopped until the operator resumes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>bad data from the robot on %1 (%2); skipped, reported once per connection</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>retrace::route</name>
    <message>
        <source>the camera reports no image size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the camera&apos;s images are %1×%2, the route &apos;%3&apos; was taught at %4×%5: the aspect ratios differ, so the images cannot be rescaled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the camera&apos;s images are %1×%2, the route &apos;%3&apos; was taught at %4×%5; use a camera at the route&apos;s resolution or allow rescaling</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the camera&apos;s calibration (%1) differs from the route &apos;%2&apos; (%3); use the camera the route was taught with or allow rescaling</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>retrace::route::LocalFileSystem</name>
    <message>
        <source>it already exists</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the destination already exists</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>retrace::sim::SimRobot</name>
    <message>
        <source>collision with %1 at (%2, %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>link to the simulated robot lost</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>retrace::sim::SimRobotLink</name>
    <message>
        <source>the simulation behind %1 is gone</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>retrace::vision</name>
    <message>
        <source>%1: no such file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot be read</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: not an OpenCV calibration file (YAML, XML or JSON)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: not an OpenCV calibration file: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the key &apos;camera_matrix&apos; is missing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: &apos;camera_matrix&apos; must be a 3×3 matrix</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: &apos;camera_matrix&apos; must have positive focal lengths fx and fy</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: &apos;image_width&apos; is missing or not a positive integer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: &apos;image_height&apos; is missing or not a positive integer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: &apos;distortion_coefficients&apos; must hold 4, 5, 8, 12 or 14 values</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: &apos;distortion_coefficients&apos; are not finite</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot be written: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the image could not be encoded as PNG</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
