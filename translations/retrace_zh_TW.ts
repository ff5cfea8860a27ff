<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_TW">
<context>
    <name>CommandLine</name>
    <message>
        <source>Show this help and exit.</source>
        <translation>顯示此說明並結束。</translation>
    </message>
    <message>
        <source>Show the version of Retrace and exit.</source>
        <translation>顯示 Retrace 的版本並結束。</translation>
    </message>
    <message>
        <source>Print debug messages of every subsystem.</source>
        <translation>輸出所有子系統的除錯訊息。</translation>
    </message>
    <message>
        <source>Print errors only, no progress or warnings.</source>
        <translation>只輸出錯誤，不輸出進度或警告。</translation>
    </message>
    <message>
        <source>Language of messages: en, de or zh_TW (default: the system's).</source>
        <translation>訊息語言：en、de 或 zh_TW（預設：系統語言）。</translation>
    </message>
    <message>
        <source>language</source>
        <translation>語言</translation>
    </message>
    <message>
        <source>Exit codes:
  0  success
  1  the task ran but failed (for example, navigation failed)
  2  usage error or bad input
</source>
        <translation>結束代碼：
  0  成功
  1  工作已執行但失敗（例如導航失敗）
  2  用法錯誤或輸入錯誤
</translation>
    </message>
    <message>
        <source>Subcommands:</source>
        <translation>子命令：</translation>
    </message>
    <message>
        <source>Show the help of a subcommand.</source>
        <translation>顯示子命令的說明。</translation>
    </message>
    <message>
        <source>Run 'retrace help SUBCOMMAND' for the options of one.</source>
        <translation>執行「retrace help 子命令」查看其選項。</translation>
    </message>
    <message>
        <source>Retrace: visual teach-and-replay navigation for mobile robots.
Without a subcommand, retrace opens the graphical application.</source>
        <translation>Retrace：行動機器人的視覺教導與重播導航。
不帶子命令時，retrace 會開啟圖形介面。</translation>
    </message>
    <message>
        <source>The subcommand to run (see below).</source>
        <translation>要執行的子命令（見下文）。</translation>
    </message>
    <message>
        <source>unknown subcommand '%1'; run 'retrace --help' for the list</source>
        <translation>未知的子命令「%1」；執行「retrace --help」查看清單</translation>
    </message>
</context>
</TS>
