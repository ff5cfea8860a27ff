<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de">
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
</context>
</TS>
