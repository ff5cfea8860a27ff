<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_TW">
<context>
    <name>ArduinoRobot</name>
    <message>
        <source>arduino: v=%1 m/s, w=%2 deg/s needs a wheel faster than max_wheel_mps=%3; both wheels scaled down</source>
        <translation>arduino：v=%1 m/s、w=%2 度/s 需要輪速超過 max_wheel_mps=%3；兩輪已等比例降速</translation>
    </message>
    <message>
        <source>no reply within %1 ms</source>
        <translation>%1 ms 內沒有回應</translation>
    </message>
    <message>
        <source>unexpected reply '%1'</source>
        <translation>非預期的回應「%1」</translation>
    </message>
    <message>
        <source>the firmware answered 'Invalid Command' (is it ros_arduino_bridge?)</source>
        <translation>韌體回應「Invalid Command」（是 ros_arduino_bridge 嗎？）</translation>
    </message>
</context>
<context>
    <name>Arguments</name>
    <message>
        <source>--%1: expected a number from %2 to %3, got '%4'</source>
        <translation>--%1：應為 %2 到 %3 之間的數字，得到「%4」</translation>
    </message>
    <message>
        <source>--%1 is required</source>
        <translation>必須指定 --%1</translation>
    </message>
    <message>
        <source>--%1: expected a whole number from %2 to %3, got '%4'</source>
        <translation>--%1：應為 %2 到 %3 之間的整數，得到「%4」</translation>
    </message>
    <message>
        <source>--%1: expected numbers from %2 to %3 separated by commas, got '%4'</source>
        <translation>--%1：應為以逗號分隔、介於 %2 到 %3 的數字，得到「%4」</translation>
    </message>
    <message>
        <source>the folder %1 does not exist</source>
        <translation>資料夾 %1 不存在</translation>
    </message>
    <message>
        <source>%1 is not a folder</source>
        <translation>%1 不是資料夾</translation>
    </message>
    <message>
        <source>the folder %1 cannot be written</source>
        <translation>無法寫入資料夾 %1</translation>
    </message>
    <message>
        <source>unexpected argument '%1'</source>
        <translation>非預期的引數「%1」</translation>
    </message>
    <message>
        <source>--out: cannot create the folder %1</source>
        <translation>--out：無法建立資料夾 %1</translation>
    </message>
</context>
<context>
    <name>AtomicFile</name>
    <message>
        <source>%1: cannot be written: %2</source>
        <translation>%1：無法寫入：%2</translation>
    </message>
</context>
<context>
    <name>BaselineParameters</name>
    <message>
        <source>%1: expected a number, got '%2'</source>
        <translation>%1：應為數字，得到「%2」</translation>
    </message>
    <message>
        <source>unknown parameter '%1' (known: %2)</source>
        <translation>未知的參數「%1」（已知：%2）</translation>
    </message>
</context>
<context>
    <name>BenchCommand</name>
    <message>
        <source>ms per rendered camera frame at 320x240 and 640x480 along the route</source>
        <translation>沿路線以 320x240 與 640x480 繪製每張相機影像所需的 ms</translation>
    </message>
    <message>
        <source>Time a part of Retrace on one thread (median and spread).</source>
        <translation>在單一執行緒上測量 Retrace 的某個部分（中位數與離散程度）。</translation>
    </message>
    <message>
        <source>The world file or builtin:NAME (default: the benchmark's).</source>
        <translation>世界檔案或 builtin:NAME（預設：該基準測試的世界）。</translation>
    </message>
    <message>
        <source>give one benchmark: %1</source>
        <translation>請指定一個基準測試：%1</translation>
    </message>
    <message>
        <source>unknown benchmark '%1'; the benchmarks are: %2</source>
        <translation>未知的基準測試「%1」；可用的基準測試：%2</translation>
    </message>
    <message>
        <source>--world: %1</source>
        <translation>--world：%1</translation>
    </message>
    <message>
        <source>benchmark %1, world %2, one thread</source>
        <translation>基準測試 %1，世界 %2，單一執行緒</translation>
    </message>
    <message>
        <source>configuration</source>
        <translation>組態</translation>
    </message>
    <message>
        <source>samples</source>
        <translation>取樣數</translation>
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
        <translation>沿路線以 SIFT 與 ORB、在 320x240 與 640x480 下每個歸航步驟（特徵、匹配、幾何、決策）所需的 ms</translation>
    </message>
    <message>
        <source>--world: %1 has nothing to measure for benchmark %2 (it needs a route with a leg longer than 0.75 m)</source>
        <translation>--world：%1 沒有可供基準測試 %2 測量的內容（需要一條有超過 0.75 m 路段的路線）</translation>
    </message>
    <message>
        <source>medians per sample:</source>
        <translation>每次取樣的中位數：</translation>
    </message>
    <message>
        <source>matches</source>
        <translation>匹配數</translation>
    </message>
    <message>
        <source>inliers</source>
        <translation>內點數</translation>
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
        <translation>對含 --waypoints 個航點（預設 1000）的路線執行每次「route check」所需的 ms，分別不使用與使用特徵快取；每種各檢查 --frames 次（預設 5）</translation>
    </message>
    <message>
        <source>Number of timed samples per configuration (default 200; route-check: 5).</source>
        <translation>每種組態的計時取樣數（預設 200；route-check：5）。</translation>
    </message>
    <message>
        <source>Waypoints of the route (route-check; default 1000).</source>
        <translation>路線的航點數（route-check；預設 1000）。</translation>
    </message>
</context>
<context>
    <name>BuiltinWorlds</name>
    <message>
        <source>Hall with a rectangular route</source>
        <translation>矩形路線的大廳</translation>
    </message>
    <message>
        <source>L-shaped hallway, 28 m</source>
        <translation>L 形走廊，28 公尺</translation>
    </message>
    <message>
        <source>L-shaped hallway with similarity, 35 m</source>
        <translation>外觀相似的 L 形走廊，35 公尺</translation>
    </message>
    <message>
        <source>Arena for single-waypoint homing</source>
        <translation>單一航點歸位場地</translation>
    </message>
    <message>
        <source>Office with a U-shaped route between two desks</source>
        <translation>兩張書桌之間 U 形路線的辦公室</translation>
    </message>
</context>
<context>
    <name>CalibrateCommand</name>
    <message>
        <source>Calibrate a camera from chessboard images and write an OpenCV calibration file.</source>
        <translation>以棋盤格影像校正相機，並寫出 OpenCV 校正檔。</translation>
    </message>
    <message>
        <source>The chessboard images: a pattern such as 'DIR/left*.jpg' (quote it) or a folder.</source>
        <translation>棋盤格影像：如「DIR/left*.jpg」的樣式（請加引號）或一個資料夾。</translation>
    </message>
    <message>
        <source>pattern</source>
        <translation>樣式</translation>
    </message>
    <message>
        <source>Inner corners of the board, COLUMNSxROWS (default 9x6).</source>
        <translation>棋盤的內角點數，欄數x列數（預設 9x6）。</translation>
    </message>
    <message>
        <source>WxH</source>
        <translation>寬x高</translation>
    </message>
    <message>
        <source>Side of one square in metres (default 0.025).</source>
        <translation>單一方格的邊長，單位公尺（預設 0.025）。</translation>
    </message>
    <message>
        <source>metres</source>
        <translation>公尺</translation>
    </message>
    <message>
        <source>Keep fx = fy (OpenCV's CALIB_FIX_ASPECT_RATIO).</source>
        <translation>固定 fx = fy（OpenCV 的 CALIB_FIX_ASPECT_RATIO）。</translation>
    </message>
    <message>
        <source>The calibration file to write (YAML).</source>
        <translation>要寫出的校正檔（YAML）。</translation>
    </message>
    <message>
        <source>file</source>
        <translation>檔案</translation>
    </message>
    <message>
        <source>--images: no image matches '%1'</source>
        <translation>--images：沒有符合「%1」的影像</translation>
    </message>
    <message>
        <source>board found in %1 of %2 images</source>
        <translation>在 %2 張影像中的 %1 張找到棋盤</translation>
    </message>
    <message>
        <source>  %1: no board</source>
        <translation>  %1：沒有棋盤</translation>
    </message>
    <message>
        <source>  %1: %2 px%3</source>
        <translation>  %1：%2 px%3</translation>
    </message>
    <message>
        <source>  (bad view: much worse than the others)</source>
        <translation>  （不良視角：比其他視角差很多）</translation>
    </message>
    <message>
        <source>image %1×%2, fx %3 px, fy %4 px, cx %5 px, cy %6 px</source>
        <translation>影像 %1×%2，fx %3 px，fy %4 px，cx %5 px，cy %6 px</translation>
    </message>
    <message>
        <source>distortion %1</source>
        <translation>畸變 %1</translation>
    </message>
    <message>
        <source>RMS reprojection error %1 px</source>
        <translation>RMS 重投影誤差 %1 px</translation>
    </message>
    <message>
        <source>wrote %1</source>
        <translation>已寫出 %1</translation>
    </message>
    <message>
        <source>warning: %1</source>
        <translation>警告：%1</translation>
    </message>
    <message>
        <source>--board: expected inner corners as COLUMNSxROWS, each from 3 to 100 (e.g. 9x6), got '%1'</source>
        <translation>--board：內角點應為 欄數x列數，各介於 3 到 100（例如 9x6），得到「%1」</translation>
    </message>
</context>
<context>
    <name>CalibrationLauncher</name>
    <message>
        <source>Calibrate a camera</source>
        <translation>校正相機</translation>
    </message>
    <message>
        <source>device:0, file:clip.avi or images:DIR</source>
        <translation>device:0、file:clip.avi 或 images:DIR</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Camera:</source>
        <translation>相機：</translation>
    </message>
    <message>
        <source>Inner corners per row:</source>
        <translation>每列內角點數：</translation>
    </message>
    <message>
        <source>Inner corners per column:</source>
        <translation>每欄內角點數：</translation>
    </message>
    <message>
        <source>Square size:</source>
        <translation>方格大小：</translation>
    </message>
    <message>
        <source>Choose a real camera: the simulator's camera is ideal already.</source>
        <translation>請選擇實體相機：模擬器的相機本來就是理想的。</translation>
    </message>
    <message>
        <source>The camera could not be opened: %1</source>
        <translation>無法開啟相機：%1</translation>
    </message>
</context>
<context>
    <name>CalibrationQuality</name>
    <message>
        <source>Too few views: %1 (at least %2 are needed to trust the result).</source>
        <translation>視角太少：%1（至少需要 %2 個才能信任結果）。</translation>
    </message>
    <message>
        <source>The views cover %1% of the image (at least %2% are needed): show the board near the edges and corners too.</source>
        <translation>視角涵蓋影像的 %1%（至少需要 %2%）：也請在邊緣和角落附近展示棋盤。</translation>
    </message>
    <message numerus="yes">
        <source>%n view(s) repeat an earlier one (almost the same corners): they add nothing.</source>
        <translation>
            <numerusform>%n 個視角與先前的重複（角點幾乎相同）：它們沒有幫助。</numerusform>
        </translation>
    </message>
    <message>
        <source>The views are too alike: the board's tilt differs by at most %1° between them (at least %2° are needed): tilt it more, to different sides.</source>
        <translation>視角太相似：棋盤的傾斜最多只相差 %1°（至少需要 %2°）：請向不同方向傾斜更多。</translation>
    </message>
</context>
<context>
    <name>CameraFactory</name>
    <message>
        <source>%1: '%2' must be a positive number</source>
        <translation>%1：「%2」必須是正數</translation>
    </message>
    <message>
        <source>%1: not a camera URI (expected %2:...)</source>
        <translation>%1：不是相機 URI（應為 %2:...）</translation>
    </message>
    <message>
        <source>%1: unknown option '%2'</source>
        <translation>%1：未知的選項「%2」</translation>
    </message>
    <message>
        <source>%1: the simulated camera needs a simulation</source>
        <translation>%1：模擬相機需要一個模擬</translation>
    </message>
    <message>
        <source>%1: names no %2</source>
        <translation>%1：未指定%2</translation>
    </message>
    <message>
        <source>device</source>
        <translation>裝置</translation>
    </message>
    <message>
        <source>file or folder</source>
        <translation>檔案或資料夾</translation>
    </message>
    <message>
        <source>%1: a device camera needs a clock</source>
        <translation>%1：裝置相機需要時鐘</translation>
    </message>
    <message>
        <source>%1: unknown camera scheme '%2' (known: %3)</source>
        <translation>%1：未知的相機 scheme「%2」（已知：%3）</translation>
    </message>
</context>
<context>
    <name>CameraFile</name>
    <message>
        <source>%1: no such file</source>
        <translation>%1：沒有此檔案</translation>
    </message>
    <message>
        <source>%1: not an OpenCV calibration file: %2</source>
        <translation>%1：不是 OpenCV 校正檔：%2</translation>
    </message>
    <message>
        <source>%1: the key 'camera_matrix' is missing</source>
        <translation>%1：缺少鍵 'camera_matrix'</translation>
    </message>
    <message>
        <source>%1: 'camera_matrix' must be a 3×3 matrix</source>
        <translation>%1：'camera_matrix' 必須是 3×3 矩陣</translation>
    </message>
    <message>
        <source>%1: 'camera_matrix' must have positive focal lengths fx and fy</source>
        <translation>%1：'camera_matrix' 的焦距 fx 與 fy 必須為正</translation>
    </message>
    <message>
        <source>%1: 'image_width' is missing or not a positive integer</source>
        <translation>%1：'image_width' 缺少或不是正整數</translation>
    </message>
    <message>
        <source>%1: 'image_height' is missing or not a positive integer</source>
        <translation>%1：'image_height' 缺少或不是正整數</translation>
    </message>
    <message>
        <source>%1: 'distortion_coefficients' must hold 4, 5, 8, 12 or 14 values</source>
        <translation>%1：'distortion_coefficients' 必須有 4、5、8、12 或 14 個值</translation>
    </message>
    <message>
        <source>%1: 'distortion_coefficients' are not finite</source>
        <translation>%1：'distortion_coefficients' 不是有限值</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>%1: '%2' must be a number of degrees within ±%3</source>
        <translation>%1：「%2」必須是 ±%3 以內的度數</translation>
    </message>
</context>
<context>
    <name>CameraMatch</name>
    <message>
        <source>the camera reports no image size</source>
        <translation>相機沒有回報影像尺寸</translation>
    </message>
    <message>
        <source>the camera's images are %1×%2, the route '%3' was taught at %4×%5: the aspect ratios differ, so the images cannot be rescaled</source>
        <translation>相機影像為 %1×%2，路線「%3」是以 %4×%5 教導的：長寬比不同，無法縮放影像</translation>
    </message>
    <message>
        <source>%1 %2 (route: %3)</source>
        <translation>%1 %2（路線：%3）</translation>
    </message>
    <message>
        <source>use a camera at the route's resolution</source>
        <translation>請使用與路線解析度相同的相機</translation>
    </message>
    <message>
        <source>use a camera at the route's resolution or allow rescaling with %1</source>
        <translation>請使用與路線解析度相同的相機，或以 %1 允許縮放</translation>
    </message>
    <message>
        <source>the camera's images are %1×%2, the route '%3' was taught at %4×%5; %6</source>
        <translation>相機影像為 %1×%2，路線「%3」是以 %4×%5 教導的；%6</translation>
    </message>
    <message>
        <source>use the camera the route was taught with</source>
        <translation>請使用教導路線時的相機</translation>
    </message>
    <message>
        <source>use the camera the route was taught with, or allow rescaling with %1</source>
        <translation>請使用教導路線時的相機，或以 %1 允許縮放</translation>
    </message>
    <message>
        <source>the camera's calibration differs from the route '%1': %2; %3</source>
        <translation>相機的校正與路線「%1」不同：%2；%3</translation>
    </message>
</context>
<context>
    <name>CameraMountText</name>
    <message>
        <source>level (assumed)</source>
        <translation>水平（假設）</translation>
    </message>
    <message>
        <source>assumed</source>
        <translation>假設</translation>
    </message>
    <message>
        <source>from the calibration file</source>
        <translation>來自校正檔</translation>
    </message>
    <message>
        <source>estimated from the teaching run, ±%1°</source>
        <translation>由教導行程估計，±%1°</translation>
    </message>
    <message>
        <source>the simulated world's</source>
        <translation>模擬世界的設定</translation>
    </message>
    <message>
        <source>pitch %1°, roll %2° (%3)</source>
        <translation>俯仰 %1°，翻滾 %2°（%3）</translation>
    </message>
</context>
<context>
    <name>CameraWatchdog</name>
    <message>
        <source>%1: reopened</source>
        <translation>%1：已重新開啟</translation>
    </message>
    <message>
        <source>%1: reopening failed: %2</source>
        <translation>%1：重新開啟失敗：%2</translation>
    </message>
    <message>
        <source>camera %1 delivers again</source>
        <translation>相機 %1 恢復提供影格</translation>
    </message>
    <message>
        <source>camera %1 stopped delivering frames %2 s ago; reopening it</source>
        <translation>相機 %1 已有 %2 s 沒有提供影格；正在重新開啟</translation>
    </message>
</context>
<context>
    <name>ChessboardCalibration</name>
    <message>
        <source>%1: not an 8-bit grey or colour image</source>
        <translation>%1：不是 8 位元灰階或彩色影像</translation>
    </message>
    <message>
        <source>%1: %2×%3 pixels, but the first view has %4×%5</source>
        <translation>%1：%2×%3 像素，但第一個視角為 %4×%5</translation>
    </message>
    <message>
        <source>the board was found in %1 of %2 views; at least 3 are needed</source>
        <translation>在 %2 個視角中的 %1 個找到棋盤；至少需要 3 個</translation>
    </message>
    <message>
        <source>the calibration failed: %1</source>
        <translation>校正失敗：%1</translation>
    </message>
    <message>
        <source>the calibration failed: the solution is not finite</source>
        <translation>校正失敗：解不是有限值</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>%1: cannot be read as an image: %2</source>
        <translation>%1：無法當作影像讀取：%2</translation>
    </message>
</context>
<context>
    <name>Collision</name>
    <message>
        <source>wall %1</source>
        <translation>牆 %1</translation>
    </message>
    <message>
        <source>door %1</source>
        <translation>門 %1</translation>
    </message>
    <message>
        <source>box %1</source>
        <translation>箱子 %1</translation>
    </message>
</context>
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
    <message>
        <source>failed in OpenCV (%1): %2</source>
        <translation>在 OpenCV 中失敗（%1）：%2</translation>
    </message>
    <message>
        <source>failed: out of memory</source>
        <translation>失敗：記憶體不足</translation>
    </message>
    <message>
        <source>failed: %1</source>
        <translation>失敗：%1</translation>
    </message>
    <message>
        <source>failed: unknown exception</source>
        <translation>失敗：未知的例外</translation>
    </message>
</context>
<context>
    <name>Create2Robot</name>
    <message>
        <source>create2: v=%1 m/s, w=%2 deg/s needs a wheel faster than %3 mm/s; both wheels scaled down</source>
        <translation>create2：v=%1 m/s、w=%2 度/s 需要輪速超過 %3 mm/s；兩輪已等比例降速</translation>
    </message>
    <message>
        <source>create2: both wheels dropped</source>
        <translation>create2：兩輪皆懸空</translation>
    </message>
    <message>
        <source>create2: left wheel dropped</source>
        <translation>create2：左輪懸空</translation>
    </message>
    <message>
        <source>create2: right wheel dropped</source>
        <translation>create2：右輪懸空</translation>
    </message>
    <message>
        <source>create2: front bumper pressed</source>
        <translation>create2：前方保險桿被按下</translation>
    </message>
    <message>
        <source>create2: left bumper pressed</source>
        <translation>create2：左側保險桿被按下</translation>
    </message>
    <message>
        <source>create2: right bumper pressed</source>
        <translation>create2：右側保險桿被按下</translation>
    </message>
    <message>
        <source>create2: the robot left Safe mode (OI mode %1: cliff, wheel drop or charger)</source>
        <translation>create2：機器人已離開 Safe 模式（OI 模式 %1：懸崖、輪子懸空或充電座）</translation>
    </message>
    <message>
        <source>create2: the robot does not enter Safe mode (OI mode %1)</source>
        <translation>create2：機器人無法進入 Safe 模式（OI 模式 %1）</translation>
    </message>
</context>
<context>
    <name>Dataset</name>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>%1:1: the header must be '%2'</source>
        <translation>%1:1：標頭必須是「%2」</translation>
    </message>
    <message>
        <source>%1:%2: %3</source>
        <translation>%1:%2: %3</translation>
    </message>
    <message>
        <source>expected %1 values, got %2</source>
        <translation>應有 %1 個值，得到 %2 個</translation>
    </message>
    <message>
        <source>value %1 '%2' is not a number</source>
        <translation>第 %1 個值「%2」不是數字</translation>
    </message>
    <message>
        <source>the time goes backwards</source>
        <translation>時間倒退</translation>
    </message>
    <message>
        <source>%1: no frame %2</source>
        <translation>%1：沒有第 %2 個影格</translation>
    </message>
    <message>
        <source>%1: no such folder</source>
        <translation>%1：沒有此資料夾</translation>
    </message>
    <message>
        <source>expected seq,t_s,file</source>
        <translation>應為 seq,t_s,file</translation>
    </message>
    <message>
        <source>seq and t_s must be numbers</source>
        <translation>seq 與 t_s 必須是數字</translation>
    </message>
    <message>
        <source>'%1' is not a file name in images/</source>
        <translation>「%1」不是 images/ 中的檔案名稱</translation>
    </message>
    <message>
        <source>frames must be in order of time and sequence number</source>
        <translation>影格必須依時間與序號排序</translation>
    </message>
</context>
<context>
    <name>DatasetJson</name>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>'format' must be "%1"</source>
        <translation>'format' 必須是 "%1"</translation>
    </message>
    <message>
        <source>'version' %1 is not supported (expected %2)</source>
        <translation>不支援 'version' %1（應為 %2）</translation>
    </message>
    <message>
        <source>'camera.%1' is missing or not a number</source>
        <translation>'camera.%1' 缺少或不是數字</translation>
    </message>
    <message>
        <source>'camera' must have a positive size</source>
        <translation>'camera' 的尺寸必須為正</translation>
    </message>
    <message>
        <source>not JSON: %1 at byte %2</source>
        <translation>不是 JSON：%1，位於第 %2 位元組</translation>
    </message>
    <message>
        <source>'camera.mount' needs the numbers pitch_deg and roll_deg</source>
        <translation>「camera.mount」需要數字 pitch_deg 與 roll_deg</translation>
    </message>
    <message>
        <source>'camera.mount.source' '%1' is unknown (use assumed, calibration, estimated or world)</source>
        <translation>「camera.mount.source」「%1」未知（請用 assumed、calibration、estimated 或 world）</translation>
    </message>
</context>
<context>
    <name>DatasetRecorder</name>
    <message>
        <source>%1: the recorder is already recording</source>
        <translation>%1：錄製器已在錄製中</translation>
    </message>
    <message>
        <source>%1: already holds a dataset; choose an empty folder</source>
        <translation>%1：已包含資料集；請選擇空的資料夾</translation>
    </message>
    <message>
        <source>%1: cannot create the folder</source>
        <translation>%1：無法建立資料夾</translation>
    </message>
    <message>
        <source>%1: cannot be written: %2</source>
        <translation>%1：無法寫入：%2</translation>
    </message>
    <message>
        <source>%1: writing failed (%2); the recording stopped</source>
        <translation>%1：寫入失敗（%2）；錄製已停止</translation>
    </message>
    <message>
        <source>%1: the recording reached its limit of %2 bytes (as on a full disk); it stopped after %3 frames</source>
        <translation>%1：錄製已達 %2 位元組的上限（如同磁碟已滿）；在 %3 個影格後停止</translation>
    </message>
    <message>
        <source>%1: writing failed (%2); the recording stopped after %3 frames</source>
        <translation>%1：寫入失敗（%2）；錄製在 %3 個影格後停止</translation>
    </message>
    <message>
        <source>%1: frame %2 cannot be encoded: %3</source>
        <translation>%1：無法編碼第 %2 個影格：%3</translation>
    </message>
    <message>
        <source>%1: cannot be written (%2); the recording stopped</source>
        <translation>%1：無法寫入（%2）；錄製已停止</translation>
    </message>
    <message>
        <source>%1; the recording stopped</source>
        <translation>%1；錄製已停止</translation>
    </message>
    <message>
        <source>%1: writing failed (%2)</source>
        <translation>%1：寫入失敗（%2）</translation>
    </message>
    <message>
        <source>%1; the recording is incomplete</source>
        <translation>%1；錄製不完整</translation>
    </message>
</context>
<context>
    <name>DeviceCamera</name>
    <message>
        <source>camera %1: %2</source>
        <translation>相機 %1：%2</translation>
    </message>
    <message>
        <source>camera %1: cannot be opened (no such V4L2 device, or busy)</source>
        <translation>相機 %1：無法開啟（沒有此 V4L2 裝置，或裝置忙碌中）</translation>
    </message>
    <message>
        <source>camera %1: asked %2×%3 at %4 fps, granted %5×%6 at %7 fps</source>
        <translation>相機 %1：要求 %2×%3、%4 fps，實際為 %5×%6、%7 fps</translation>
    </message>
</context>
<context>
    <name>DriveCommand</name>
    <message>
        <source>none</source>
        <translation>無</translation>
    </message>
    <message>
        <source>collision</source>
        <translation>碰撞</translation>
    </message>
    <message>
        <source>wheel drop</source>
        <translation>輪子懸空</translation>
    </message>
    <message>
        <source>stall</source>
        <translation>卡住</translation>
    </message>
    <message>
        <source>link lost</source>
        <translation>連線中斷</translation>
    </message>
    <message>
        <source>mode lost</source>
        <translation>模式中斷</translation>
    </message>
    <message>
        <source>Drive a robot at a constant speed for a few seconds and print its odometry (a smoke test of the link).</source>
        <translation>讓機器人以固定速度行駛幾秒並輸出其里程計（連線的快速測試）。</translation>
    </message>
    <message>
        <source>The robot URI, e.g. create2:/dev/ttyUSB0, kobuki:/dev/ttyUSB0 or arduino:/dev/ttyACM0?ticks_per_m=1000&amp;base_m=0.3.</source>
        <translation>機器人 URI，例如 create2:/dev/ttyUSB0、kobuki:/dev/ttyUSB0 或 arduino:/dev/ttyACM0?ticks_per_m=1000&amp;base_m=0.3。</translation>
    </message>
    <message>
        <source>Forward speed, m/s (default 0.1).</source>
        <translation>前進速度，m/s（預設 0.1）。</translation>
    </message>
    <message>
        <source>Turn rate, degrees/s, &gt; 0 turns right (default 0).</source>
        <translation>轉向速率，度/s，&gt; 0 為右轉（預設 0）。</translation>
    </message>
    <message>
        <source>How long to drive, s (default 2).</source>
        <translation>行駛時間，s（預設 2）。</translation>
    </message>
    <message>
        <source>fault: %1: %2</source>
        <translation>故障：%1：%2</translation>
    </message>
    <message>
        <source>limit: %1</source>
        <translation>限制：%1</translation>
    </message>
    <message>
        <source>the robot on %1 does not answer</source>
        <translation>%1 上的機器人沒有回應</translation>
    </message>
    <message>
        <source>interrupted by %1: stopping</source>
        <translation>已被 %1 中斷：正在停止</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>已停止</translation>
    </message>
    <message>
        <source>t=%1 s x=%2 m z=%3 m heading=%4 deg v=%5 m/s w=%6 deg/s</source>
        <translation>t=%1 s x=%2 m z=%3 m 航向=%4 度 v=%5 m/s w=%6 度/s</translation>
    </message>
    <message>
        <source>the stop could not be sent: the link to %1 is down; the robot may still be moving</source>
        <translation>無法送出停止指令：與 %1 的連線已中斷；機器人可能仍在移動</translation>
    </message>
</context>
<context>
    <name>Elide</name>
    <message>
        <source>%1… (%2 characters)</source>
        <translation>%1…（%2 個字元）</translation>
    </message>
</context>
<context>
    <name>EmulateCommand</name>
    <message>
        <source>Run a robot's firmware emulator on a pseudo-terminal and print its path.</source>
        <translation>在虛擬終端機上執行機器人的韌體模擬器，並輸出其路徑。</translation>
    </message>
    <message>
        <source>create2, kobuki or arduino.</source>
        <translation>create2、kobuki 或 arduino。</translation>
    </message>
    <message>
        <source>Start at this world's route start (FILE or builtin:NAME).</source>
        <translation>從此世界的路線起點開始（FILE 或 builtin:NAME）。</translation>
    </message>
    <message>
        <source>Also make this symlink to the pty, a path that stays the same.</source>
        <translation>另外建立指向該 pty 的符號連結，作為固定不變的路徑。</translation>
    </message>
    <message>
        <source>Start with faults switched on: a comma-separated list of silence, garbage, bad-checksum, bump, wheel-drop, noise, truncated, header-only, oversized-length, flood, encoder-jump.</source>
        <translation>啟動時即開啟故障：以逗號分隔的清單，可含 silence、garbage、bad-checksum、bump、wheel-drop、noise、truncated、header-only、oversized-length、flood、encoder-jump。</translation>
    </message>
    <message>
        <source>give one protocol: create2, kobuki or arduino</source>
        <translation>請指定一個協定：create2、kobuki 或 arduino</translation>
    </message>
    <message>
        <source>unknown protocol '%1' (known: create2, kobuki, arduino)</source>
        <translation>未知的協定「%1」（已知：create2、kobuki、arduino）</translation>
    </message>
    <message>
        <source>--fault: unknown fault '%1' (known: %2)</source>
        <translation>--fault：未知的故障「%1」（已知：%2）</translation>
    </message>
    <message>
        <source>try: retrace drive --robot %1:%2</source>
        <translation>試試：retrace drive --robot %1:%2</translation>
    </message>
    <message>
        <source>truth: x=%1 m z=%2 m heading=%3 deg</source>
        <translation>真值：x=%1 m z=%2 m 航向=%3 度</translation>
    </message>
    <message>
        <source>--link: %1 exists and is not a symlink; it is not replaced</source>
        <translation>--link：%1 已存在且不是符號連結；不會被取代</translation>
    </message>
</context>
<context>
    <name>ExperimentCommand</name>
    <message>
        <source>Folder for NAME.json, NAME.md and the plots.</source>
        <translation>存放 NAME.json、NAME.md 與圖表的資料夾。</translation>
    </message>
    <message>
        <source>dir</source>
        <translation>資料夾</translation>
    </message>
    <message>
        <source>Trials (table2: 30, table3: 3 per cell, table1: 1 per world, fig6: landmark sets, 1).</source>
        <translation>試驗次數（table2：30，table3：每格 3 次，table1：每個世界 1 次，fig6：地標組數，1）。</translation>
    </message>
    <message>
        <source>n</source>
        <translation>n</translation>
    </message>
    <message>
        <source>Seed of the whole run (default 1).</source>
        <translation>整次執行的亂數種子（預設 1）。</translation>
    </message>
    <message>
        <source>Trials run in parallel (default: all cores).</source>
        <translation>平行執行的試驗數（預設：所有核心）。</translation>
    </message>
    <message>
        <source>table3: comma-separated replay speeds in m/s (default 0.04,0.08,0.1,0.2,0.5,1).</source>
        <translation>table3：以逗號分隔的重播速度，單位 m/s（預設 0.04,0.08,0.1,0.2,0.5,1）。</translation>
    </message>
    <message>
        <source>list</source>
        <translation>list</translation>
    </message>
    <message>
        <source>expected one experiment name (%1)</source>
        <translation>應指定一個實驗名稱（%1）</translation>
    </message>
    <message>
        <source>unknown experiment '%1' (known: %2)</source>
        <translation>未知的實驗「%1」（已知：%2）</translation>
    </message>
    <message>
        <source>%1 done in %2 s with %3 jobs; wrote %4</source>
        <translation>%1 以 %3 個工作在 %2 s 內完成；已寫出 %4</translation>
    </message>
    <message>
        <source>Rerun one of the paper's experiments (table1, table2, table3, fig6) in the simulator, or homing in generated worlds (unseen).</source>
        <translation>在模擬器中重跑論文的實驗之一（table1、table2、table3、fig6），或在生成的世界中歸航（unseen）。</translation>
    </message>
    <message>
        <source>table1, table2, table3, fig6 or unseen.</source>
        <translation>table1、table2、table3、fig6 或 unseen。</translation>
    </message>
    <message>
        <source>unseen: generated worlds (default 50).</source>
        <translation>unseen：生成的世界數（預設 50）。</translation>
    </message>
    <message>
        <source>--worlds is for the unseen experiment</source>
        <translation>--worlds 只用於 unseen 實驗</translation>
    </message>
</context>
<context>
    <name>Experiments</name>
    <message>
        <source>multi-waypoint replays of hall-rectangle, hallway-l28, hallway-l35-similar</source>
        <translation>在 hall-rectangle、hallway-l28、hallway-l35-similar 中的多航點重播</translation>
    </message>
    <message>
        <source>single-waypoint homing in homing-arena: mvh, evh, mvh-disp (30 trials)</source>
        <translation>在 homing-arena 中的單航點歸航：mvh、evh、mvh-disp（30 次試驗）</translation>
    </message>
    <message>
        <source>office-u at 4-100 cm/s: mvh against qvn (3 trials per cell)</source>
        <translation>office-u 於 4-100 cm/s：mvh 對比 qvn（每格 3 次試驗）</translation>
    </message>
    <message>
        <source>the mean |v - v'| field around a waypoint (pure geometry)</source>
        <translation>航點周圍的平均 |v - v'| 場（純幾何）</translation>
    </message>
    <message>
        <source>generated buildings, taught and replayed, also under changed conditions</source>
        <translation>生成的建築，示教並重播，也在改變的條件下</translation>
    </message>
</context>
<context>
    <name>FeatureCache</name>
    <message>
        <source>it leads outside the route folder, to %1</source>
        <translation>它指向路線資料夾之外：%1</translation>
    </message>
    <message>
        <source>not a feature cache file of version %1</source>
        <translation>不是版本 %1 的特徵快取檔</translation>
    </message>
    <message>
        <source>the keypoints and descriptors do not match keypoint_count</source>
        <translation>關鍵點與描述子和 keypoint_count 不符</translation>
    </message>
</context>
<context>
    <name>Fig6</name>
    <message>
        <source>Pure geometry: the paper's camera (320×240, fx = %1 px, 0.45 m above the floor), %2 random landmarks inside the waypoint's field of view 6–12 m ahead, %3 landmark set(s), the robot with the waypoint's heading at every point of a 10 m × 10 m grid in 10 cm steps.</source>
        <translation>純幾何：論文中的相機（320×240，fx = %1 px，離地 0.45 m），在航點視野中前方 6–12 m 處隨機放置 %2 個地標，共 %3 組地標；機器人以航點的航向位於 10 m × 10 m 網格（間距 10 cm）的每一點。</translation>
    </message>
    <message>
        <source>Files: fig6.csv (the field), fig6-field.png (heat map), fig6-cuts.png (the cuts, the 4 px arrival threshold dashed).</source>
        <translation>檔案：fig6.csv（場）、fig6-field.png（熱圖）、fig6-cuts.png（剖面，虛線為 4 px 抵達門檻）。</translation>
    </message>
</context>
<context>
    <name>FileStorageText</name>
    <message>
        <source>nested too deeply: more than %1 levels by line %2</source>
        <translation>巢狀層級過深：到第 %2 行已超過 %1 層</translation>
    </message>
    <message>
        <source>holds more than %1 opening brackets or XML elements (by line %2)</source>
        <translation>含有超過 %1 個左括號或 XML 元素（到第 %2 行為止）</translation>
    </message>
    <message>
        <source>cannot be decompressed (zlib cannot start)</source>
        <translation>無法解壓縮（zlib 無法啟動）</translation>
    </message>
    <message>
        <source>decompresses to more than %1 bytes</source>
        <translation>解壓縮後超過 %1 位元組</translation>
    </message>
    <message>
        <source>is damaged gzip data (%1)</source>
        <translation>是損壞的 gzip 資料（%1）</translation>
    </message>
    <message>
        <source>cut short</source>
        <translation>提前截斷</translation>
    </message>
    <message>
        <source>is too large (%1 bytes; at most %2)</source>
        <translation>太大（%1 位元組；最多 %2）</translation>
    </message>
    <message>
        <source>OpenCV cannot parse it as YAML, XML or JSON</source>
        <translation>OpenCV 無法將其解析為 YAML、XML 或 JSON</translation>
    </message>
    <message>
        <source>OpenCV cannot parse it as YAML, XML or JSON (%1)</source>
        <translation>OpenCV 無法將其解析為 YAML、XML 或 JSON（%1）</translation>
    </message>
</context>
<context>
    <name>FileSystem</name>
    <message>
        <source>it already exists</source>
        <translation>已存在</translation>
    </message>
    <message>
        <source>the destination already exists</source>
        <translation>目的地已存在</translation>
    </message>
</context>
<context>
    <name>FirmwareEmulator</name>
    <message>
        <source>openpty failed: %1</source>
        <translation>openpty 失敗：%1</translation>
    </message>
    <message>
        <source>cannot make the link %1 to %2</source>
        <translation>無法建立指向 %2 的連結 %1</translation>
    </message>
    <message>
        <source>cannot make the link %1: something that is not a symlink is in the way</source>
        <translation>無法建立連結 %1：該處已有不是符號連結的東西</translation>
    </message>
</context>
<context>
    <name>GamepadMapping</name>
    <message>
        <source>Left stick, left/right</source>
        <translation>左搖桿，左右</translation>
    </message>
    <message>
        <source>Left stick, up/down</source>
        <translation>左搖桿，上下</translation>
    </message>
    <message>
        <source>Right stick, left/right</source>
        <translation>右搖桿，左右</translation>
    </message>
    <message>
        <source>Right stick, up/down</source>
        <translation>右搖桿，上下</translation>
    </message>
    <message>
        <source>Left trigger</source>
        <translation>左扳機</translation>
    </message>
    <message>
        <source>Right trigger</source>
        <translation>右扳機</translation>
    </message>
</context>
<context>
    <name>GuiCommand</name>
    <message>
        <source>Open the operator's application (the default without a subcommand).</source>
        <translation>開啟操作員應用程式（不帶子命令時的預設）。</translation>
    </message>
    <message>
        <source>Simulated world: builtin:NAME or a world file.</source>
        <translation>模擬世界：builtin:NAME 或世界檔案。</translation>
    </message>
    <message>
        <source>world</source>
        <translation>世界</translation>
    </message>
    <message>
        <source>Route folder to open (NAME.retrace).</source>
        <translation>要開啟的路線資料夾（NAME.retrace）。</translation>
    </message>
    <message>
        <source>folder</source>
        <translation>資料夾</translation>
    </message>
    <message>
        <source>Robot URI (default sim:).</source>
        <translation>機器人 URI（預設 sim:）。</translation>
    </message>
    <message>
        <source>uri</source>
        <translation>uri</translation>
    </message>
    <message>
        <source>Camera URI (default sim:).</source>
        <translation>相機 URI（預設 sim:）。</translation>
    </message>
    <message>
        <source>Save each mode as PNG into this folder (teach, route, replay, map), then exit.</source>
        <translation>將每個模式（teach、route、replay、map）以 PNG 儲存到此資料夾，然後結束。</translation>
    </message>
    <message>
        <source>Start the replay at once, print its summary and the GUI's worst event-loop stall when it ends, then exit (1 if it failed).</source>
        <translation>立即開始重播，結束時輸出摘要與 GUI 事件迴圈最長的停頓，然後結束（失敗時為 1）。</translation>
    </message>
    <message>
        <source>With --replay-and-quit: press Stop after this many wall-clock seconds (0: never).</source>
        <translation>搭配 --replay-and-quit：經過這麼多秒實際時間後按下停止（0：永不）。</translation>
    </message>
    <message>
        <source>seconds</source>
        <translation>秒數</translation>
    </message>
    <message>
        <source>Simulated seconds per wall second (default 1; 0: as fast as possible).</source>
        <translation>每實際秒的模擬秒數（預設 1；0：盡可能快）。</translation>
    </message>
    <message>
        <source>rate</source>
        <translation>速率</translation>
    </message>
    <message>
        <source>success</source>
        <translation>成功</translation>
    </message>
    <message>
        <source>failed: %1</source>
        <translation>失敗：%1</translation>
    </message>
    <message>
        <source>duration %1 s, distance %2 m</source>
        <translation>耗時 %1 s，距離 %2 m</translation>
    </message>
    <message>
        <source>worst GUI event-loop stall: %1 ms (%2 over 50 ms in %3 ticks)</source>
        <translation>GUI 事件迴圈最長停頓：%1 ms（%3 個週期中有 %2 個超過 50 ms）</translation>
    </message>
    <message>
        <source>wrote %1</source>
        <translation>已寫出 %1</translation>
    </message>
    <message>
        <source>retrace gui: %1: stopping the robot and quitting</source>
        <translation>retrace gui：%1：正在停止機器人並結束</translation>
    </message>
    <message>
        <source>With --replay-and-quit: the replay method (mvh, mvh-disp, evh or qvn; default: the Replay mode's choice).</source>
        <translation>搭配 --replay-and-quit：重播方法（mvh、mvh-disp、evh 或 qvn；預設：重播模式中的選擇）。</translation>
    </message>
    <message>
        <source>method</source>
        <translation>方法</translation>
    </message>
    <message>
        <source>With --replay-and-quit: the folder for report.json and telemetry.csv (default: a new folder beside the route).</source>
        <translation>搭配 --replay-and-quit：存放 report.json 與 telemetry.csv 的資料夾（預設：路線旁的新資料夾）。</translation>
    </message>
    <message>
        <source>dir</source>
        <translation>資料夾</translation>
    </message>
    <message>
        <source>--%1 goes with --replay-and-quit</source>
        <translation>--%1 須搭配 --replay-and-quit</translation>
    </message>
    <message>
        <source>--method: expected one of %1, got '%2'</source>
        <translation>--method：應為 %1 之一，得到「%2」</translation>
    </message>
</context>
<context>
    <name>ImageDecoder</name>
    <message>
        <source>the JPEG file is truncated (it ends before its end-of-image marker)</source>
        <translation>JPEG 檔案已截斷（在影像結束標記之前就結束了）</translation>
    </message>
    <message>
        <source>not a readable image (%1 bytes; not a PNG, JPEG, BMP, TIFF, WebP, PNM or Sun raster file)</source>
        <translation>不是可讀取的影像（%1 位元組；不是 PNG、JPEG、BMP、TIFF、WebP、PNM 或 Sun raster 檔案）</translation>
    </message>
    <message>
        <source>not a readable image (its %1 header gives a size of %2×%3)</source>
        <translation>不是可讀取的影像（其 %1 標頭記載的尺寸為 %2×%3）</translation>
    </message>
    <message>
        <source>the %1 image of %2×%3 pixels is too large (at most %4 pixels wide and high and %5 megapixels)</source>
        <translation>%2×%3 像素的 %1 影像太大（寬與高最多 %4 像素，且最多 %5 百萬像素）</translation>
    </message>
    <message>
        <source>not a readable image (%1 bytes; a damaged %2 file)</source>
        <translation>不是可讀取的影像（%1 位元組；損壞的 %2 檔案）</translation>
    </message>
</context>
<context>
    <name>ImageFile</name>
    <message>
        <source>%1: the image could not be encoded as PNG</source>
        <translation>%1：無法將影像編碼為 PNG</translation>
    </message>
    <message>
        <source>%1: no such file</source>
        <translation>%1：沒有此檔案</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
</context>
<context>
    <name>ImageSequenceCamera</name>
    <message>
        <source>%1: no such folder</source>
        <translation>%1：沒有此資料夾</translation>
    </message>
    <message>
        <source>%1: the folder holds no images</source>
        <translation>%1：資料夾中沒有影像</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>%1:%2: expected 'NAME T_S' or 'T_S'</source>
        <translation>%1:%2：應為「NAME T_S」或「T_S」</translation>
    </message>
    <message>
        <source>%1:%2: more times than the %3 images</source>
        <translation>%1:%2：時間數多於 %3 張影像</translation>
    </message>
    <message>
        <source>%1:%2: names '%3', but image %4 is '%5'</source>
        <translation>%1:%2：指定為「%3」，但第 %4 張影像為「%5」</translation>
    </message>
    <message>
        <source>%1:%2: the time %3 s does not increase</source>
        <translation>%1:%2：時間 %3 s 沒有遞增</translation>
    </message>
    <message>
        <source>%1: %2 times for %3 images</source>
        <translation>%1：%3 張影像有 %2 個時間</translation>
    </message>
    <message>
        <source>%1: not a readable 8-bit grey or colour image; skipped</source>
        <translation>%1：不是可讀取的 8 位元灰階或彩色影像；已略過</translation>
    </message>
    <message>
        <source>%1: %2; skipped</source>
        <translation>%1：%2；已略過</translation>
    </message>
</context>
<context>
    <name>InputFile</name>
    <message>
        <source>does not exist</source>
        <translation>不存在</translation>
    </message>
    <message>
        <source>does not exist (a part of its path is not a folder)</source>
        <translation>不存在（路徑中有一部分不是資料夾）</translation>
    </message>
    <message>
        <source>cannot be read: permission denied</source>
        <translation>無法讀取：權限不足</translation>
    </message>
    <message>
        <source>cannot be read: too many levels of symbolic links</source>
        <translation>無法讀取：符號連結層數過多</translation>
    </message>
    <message>
        <source>cannot be read: %1</source>
        <translation>無法讀取：%1</translation>
    </message>
    <message>
        <source>is a FIFO (named pipe), not a regular file</source>
        <translation>是 FIFO（具名管道），不是一般檔案</translation>
    </message>
    <message>
        <source>is a folder, not a regular file</source>
        <translation>是資料夾，不是一般檔案</translation>
    </message>
    <message>
        <source>is a device, not a regular file</source>
        <translation>是裝置，不是一般檔案</translation>
    </message>
    <message>
        <source>is a socket, not a regular file</source>
        <translation>是 socket，不是一般檔案</translation>
    </message>
    <message>
        <source>is not a regular file</source>
        <translation>不是一般檔案</translation>
    </message>
    <message>
        <source>is too large (%1 bytes; at most %2)</source>
        <translation>太大（%1 位元組；最多 %2）</translation>
    </message>
    <message>
        <source>does not exist (the path is empty)</source>
        <translation>不存在（路徑為空）</translation>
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
        <translation>布林值（%1）</translation>
    </message>
    <message>
        <source>a number (%1)</source>
        <translation>數字（%1）</translation>
    </message>
    <message>
        <source>a string ("%1")</source>
        <translation>字串（"%1"）</translation>
    </message>
    <message>
        <source>an array</source>
        <translation>陣列</translation>
    </message>
    <message>
        <source>an object</source>
        <translation>物件</translation>
    </message>
    <message>
        <source>nothing</source>
        <translation>無內容</translation>
    </message>
    <message>
        <source>expected a number, got %1</source>
        <translation>應為數字，得到 %1</translation>
    </message>
    <message>
        <source>expected a finite number</source>
        <translation>應為有限的數字</translation>
    </message>
    <message>
        <source>must be at most %1, got %2</source>
        <translation>最多只能是 %1，得到 %2</translation>
    </message>
    <message>
        <source>must be positive, got %1</source>
        <translation>必須是正數，得到 %1</translation>
    </message>
    <message>
        <source>must not be negative, got %1</source>
        <translation>不可為負數，得到 %1</translation>
    </message>
    <message>
        <source>must be between %1 and %2, got %3</source>
        <translation>必須介於 %1 與 %2 之間，得到 %3</translation>
    </message>
    <message>
        <source>must be greater than %1 and less than %2, got %3</source>
        <translation>必須大於 %1 且小於 %2，得到 %3</translation>
    </message>
    <message>
        <source>expected a whole number, got %1</source>
        <translation>應為整數，得到 %1</translation>
    </message>
    <message>
        <source>expected a string, got %1</source>
        <translation>應為字串，得到 %1</translation>
    </message>
    <message>
        <source>expected true or false, got %1</source>
        <translation>應為 true 或 false，得到 %1</translation>
    </message>
    <message>
        <source>expected an array of %1 numbers</source>
        <translation>應為含 %1 個數字的陣列</translation>
    </message>
    <message>
        <source>expected an array, got %1</source>
        <translation>應為陣列，得到 %1</translation>
    </message>
    <message>
        <source>unknown key (allowed here: %1)</source>
        <translation>未知的鍵（此處允許：%1）</translation>
    </message>
    <message>
        <source>expected an object, got %1</source>
        <translation>應為物件，得到 %1</translation>
    </message>
    <message>
        <source>required key is missing</source>
        <translation>缺少必要的鍵</translation>
    </message>
    <message>
        <source>not valid JSON at line %1, column %2 (byte %3 of %4): %5</source>
        <translation>第 %1 行第 %2 欄（第 %3 位元組，共 %4 位元組）不是有效的 JSON：%5</translation>
    </message>
    <message>
        <source>expected a JSON object at the top level</source>
        <translation>最上層應為 JSON 物件</translation>
    </message>
    <message>
        <source>required key is missing; the file should start with "format": "%1"</source>
        <translation>缺少必要的鍵；檔案應以 "format": "%1" 開頭</translation>
    </message>
    <message>
        <source>expected "%1", got "%2"</source>
        <translation>應為 "%1"，得到 "%2"</translation>
    </message>
    <message>
        <source>version %1 is not supported; this build reads version %2</source>
        <translation>不支援版本 %1；此版本只讀取版本 %2</translation>
    </message>
</context>
<context>
    <name>KobukiRobot</name>
    <message>
        <source>kobuki: v=%1 m/s, w=%2 deg/s needs a wheel faster than %3 mm/s; both wheels scaled down</source>
        <translation>kobuki：v=%1 m/s、w=%2 度/s 需要輪速超過 %3 mm/s；兩輪已等比例降速</translation>
    </message>
    <message>
        <source>kobuki: left wheel dropped</source>
        <translation>kobuki：左輪懸空</translation>
    </message>
    <message>
        <source>kobuki: right wheel dropped</source>
        <translation>kobuki：右輪懸空</translation>
    </message>
    <message>
        <source>kobuki: centre bumper pressed</source>
        <translation>kobuki：中央保險桿被按下</translation>
    </message>
    <message>
        <source>kobuki: left bumper pressed</source>
        <translation>kobuki：左側保險桿被按下</translation>
    </message>
    <message>
        <source>kobuki: right bumper pressed</source>
        <translation>kobuki：右側保險桿被按下</translation>
    </message>
</context>
<context>
    <name>MatchCommand</name>
    <message>
        <source>Match two images: matches, inliers, direction φ, yaw, mean |Δu| and |Δv|.</source>
        <translation>比對兩張影像：匹配數、內點數、方向 φ、偏航、平均 |Δu| 與 |Δv|。</translation>
    </message>
    <message>
        <source>The current view (camera 1), an image file.</source>
        <translation>目前視角（相機 1），一個影像檔。</translation>
    </message>
    <message>
        <source>The reference view (camera 2), the same size. φ &gt; 0: B was taken to the right of A.</source>
        <translation>參考視角（相機 2），尺寸相同。φ &gt; 0：B 拍攝於 A 的右方。</translation>
    </message>
    <message>
        <source>OpenCV calibration file (camera_matrix, distortion_coefficients, image_width, image_height). Without it a nominal camera is assumed: 62.2° horizontal field of view, square pixels, centred.</source>
        <translation>OpenCV 校正檔（camera_matrix、distortion_coefficients、image_width、image_height）。若未提供，則假設為標稱相機：水平視野 62.2°、正方形像素、主點置中。</translation>
    </message>
    <message>
        <source>file</source>
        <translation>檔案</translation>
    </message>
    <message>
        <source>Feature type: sift (default), orb or akaze.</source>
        <translation>特徵類型：sift（預設）、orb 或 akaze。</translation>
    </message>
    <message>
        <source>type</source>
        <translation>類型</translation>
    </message>
    <message>
        <source>Write both images side by side with the matches drawn (inliers green, outliers red) to this PNG file.</source>
        <translation>將兩張影像並排並畫出匹配（內點為綠色、離群點為紅色），寫入此 PNG 檔。</translation>
    </message>
    <message>
        <source>Print a JSON object instead of text.</source>
        <translation>輸出 JSON 物件而非文字。</translation>
    </message>
    <message>
        <source>expects two image files, A and B (got %1)</source>
        <translation>需要兩個影像檔 A 與 B（得到 %1 個）</translation>
    </message>
    <message>
        <source>--features: unknown feature type '%1' (use sift, orb or akaze)</source>
        <translation>--features：未知的特徵類型「%1」（請使用 sift、orb 或 akaze）</translation>
    </message>
    <message>
        <source>%1 is %2×%3 but %4 is %5×%6: the two images must have the same size</source>
        <translation>%1 為 %2×%3，但 %4 為 %5×%6：兩張影像必須同樣大小</translation>
    </message>
    <message>
        <source>--out: %1</source>
        <translation>--out：%1</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>未知</translation>
    </message>
    <message>
        <source>%1 (fx %2 px, fy %3 px, cx %4 px, cy %5 px)</source>
        <translation>%1（fx %2 px，fy %3 px，cx %4 px，cy %5 px）</translation>
    </message>
    <message>
        <source>nominal, assumed because no --camera was given: %1° horizontal field of view across %2 px (fx = fy = %3 px, centred); φ and yaw are approximate</source>
        <translation>標稱值，因未指定 --camera 而假設：%2 px 寬的水平視野為 %1°（fx = fy = %3 px，主點置中）；φ 與偏航為近似值</translation>
    </message>
    <message>
        <source>valid</source>
        <translation>有效</translation>
    </message>
    <message>
        <source>Calibration file of the camera that took B, when another camera than A's (the second camera of a stereo pair). Needs --camera; A's mount applies to both.</source>
        <translation>拍攝 B 的相機的校正檔，當它不是 A 的相機時（立體相機對的第二台）。需要 --camera；A 的安裝方式適用於兩者。</translation>
    </message>
    <message>
        <source>With --camera: fit a general essential matrix (five degrees of freedom, tested for a planar scene) instead of a motion on a level floor (two), for a handheld camera or one that also pitches or rolls between the views.</source>
        <translation>搭配 --camera：擬合一般本質矩陣（五個自由度，並檢查平面場景），而非水平地面上的運動（兩個自由度），用於手持相機或在兩個視角間也會俯仰或側傾的相機。</translation>
    </message>
    <message>
        <source>--camera-b needs --camera (the calibration of A)</source>
        <translation>--camera-b 需要 --camera（A 的校正）</translation>
    </message>
    <message>
        <source>--%1: %2</source>
        <translation>--%1：%2</translation>
    </message>
    <message>
        <source>--%1: %2 is calibrated for %3×%4 images but the images are %5×%6</source>
        <translation>--%1：%2 是為 %3×%4 的影像校正的，但影像是 %5×%6</translation>
    </message>
    <message>
        <source>With --camera: keep the first matches (image-wide ratio test) instead of matching again among the pairs the estimated motion explains.</source>
        <translation>搭配 --camera：保留第一次的匹配（全影像比值檢定），而不在估計運動所能解釋的配對中重新匹配。</translation>
    </message>
</context>
<context>
    <name>MotionEstimator</name>
    <message>
        <source>too few matches for the epipolar geometry</source>
        <translation>匹配太少，無法求得對極幾何</translation>
    </message>
    <message>
        <source>too few matches agree with one epipolar geometry</source>
        <translation>符合同一對極幾何的匹配太少</translation>
    </message>
    <message>
        <source>the epipolar geometry could not be estimated</source>
        <translation>無法估計對極幾何</translation>
    </message>
    <message>
        <source>the baseline is too short for a direction (the views differ by a rotation only)</source>
        <translation>基線太短，無法求得方向（兩個視角只差一個旋轉）</translation>
    </message>
    <message>
        <source>the images (or the camera) differ in size</source>
        <translation>影像（或相機）的尺寸不同</translation>
    </message>
    <message>
        <source>the feature sets are of different types</source>
        <translation>特徵集的類型不同</translation>
    </message>
    <message>
        <source>one plane explains the matches and its two readings of the motion disagree: no direction</source>
        <translation>一個平面即可解釋這些配對，而它對運動的兩種解讀互相矛盾：沒有方向</translation>
    </message>
    <message>
        <source>a general motion explains clearly more matches than one on a level floor: no direction (check the camera's calibration and mount)</source>
        <translation>一般運動解釋的配對明顯多於水平地面上的運動：沒有方向（請檢查相機的校正與安裝）</translation>
    </message>
</context>
<context>
    <name>MountEstimation</name>
    <message numerus="yes">
        <source>only %n usable pair(s) of views (a turn of %1° or more, or travel with %2 px of parallax; at least 3 needed)</source>
        <translation>
            <numerusform>只有 %n 組可用的視角對（轉動 %1° 以上，或移動產生 %2 px 視差；至少需要 3 組）</numerusform>
        </translation>
    </message>
    <message>
        <source>the robot did not turn by %1° or more between views and travelled in one direction only: that fixes the camera's pitch but not its roll</source>
        <translation>機器人在視角之間沒有轉動 %1° 以上，且只朝一個方向移動：這能確定相機的俯仰，但無法確定側傾</translation>
    </message>
    <message>
        <source>the motion leaves the floor's direction open (conditioning %1, at least %2 needed): teach with turns</source>
        <translation>此運動無法確定地面的方向（條件數 %1，至少需要 %2）：教導時請加入轉彎</translation>
    </message>
    <message>
        <source>the pairs of views disagree: ±%1° (at most ±%2°)</source>
        <translation>各視角對互相矛盾：±%1°（最多 ±%2°）</translation>
    </message>
</context>
<context>
    <name>MvhParameters</name>
    <message>
        <source>%1: expected a number, got '%2'</source>
        <translation>%1：應為數字，得到「%2」</translation>
    </message>
    <message>
        <source>unknown parameter '%1' (known: %2)</source>
        <translation>未知的參數「%1」（已知：%2）</translation>
    </message>
</context>
<context>
    <name>Plot</name>
    <message>
        <source>%1: cannot encode PNG</source>
        <translation>%1：無法編碼 PNG</translation>
    </message>
</context>
<context>
    <name>PortsCommand</name>
    <message>
        <source>List the serial ports a robot can be plugged into.</source>
        <translation>列出可連接機器人的序列埠。</translation>
    </message>
    <message>
        <source>ports takes no argument</source>
        <translation>ports 不接受引數</translation>
    </message>
    <message>
        <source>no serial ports found (pseudo-terminals from `retrace emulate` are not listed; use their /dev/pts/N path)</source>
        <translation>找不到序列埠（不會列出 `retrace emulate` 的虛擬終端機；請使用其 /dev/pts/N 路徑）</translation>
    </message>
</context>
<context>
    <name>QvnMilestones</name>
    <message>
        <source>teaching.qvn_segments: %1</source>
        <translation>teaching.qvn_segments：%1</translation>
    </message>
    <message>
        <source>'segments' must be an array</source>
        <translation>'segments' 必須是陣列</translation>
    </message>
    <message>
        <source>segment %1: expected curvature_per_m, duration_s and features</source>
        <translation>區段 %1：應有 curvature_per_m、duration_s 與 features</translation>
    </message>
    <message>
        <source>segment %1: a feature must be [u0, v0, u1, v1]</source>
        <translation>區段 %1：特徵必須為 [u0, v0, u1, v1]</translation>
    </message>
    <message>
        <source>not valid JSON at character %1: %2</source>
        <translation>第 %1 個字元處不是有效的 JSON：%2</translation>
    </message>
    <message>
        <source>segment %1: duration_s must be more than 0 s, got %2</source>
        <translation>區段 %1：duration_s 必須大於 0 s，得到 %2</translation>
    </message>
    <message>
        <source>segment %1: a feature's coordinates must be numbers</source>
        <translation>區段 %1：特徵的座標必須是數字</translation>
    </message>
</context>
<context>
    <name>QvnTeach</name>
    <message>
        <source>%1: the world has no route to teach</source>
        <translation>%1：世界中沒有可教導的路線</translation>
    </message>
    <message>
        <source>the camera did not open: %1</source>
        <translation>相機無法開啟：%1</translation>
    </message>
    <message>
        <source>the camera gave no frame</source>
        <translation>相機沒有提供影格</translation>
    </message>
    <message>
        <source>teaching stopped: %1</source>
        <translation>教導已停止：%1</translation>
    </message>
    <message>
        <source>teaching did not finish within %1 s of simulated time</source>
        <translation>教導未在模擬時間 %1 s 內完成</translation>
    </message>
</context>
<context>
    <name>RenderCommand</name>
    <message>
        <source>Render what the simulated camera sees at a pose.</source>
        <translation>繪製模擬相機在某個姿態下看到的畫面。</translation>
    </message>
    <message>
        <source>The world file or builtin:NAME (required).</source>
        <translation>世界檔案或 builtin:NAME（必填）。</translation>
    </message>
    <message>
        <source>The camera pose X,Z,HEADING in metres and degrees (heading 0 looks along +z, 90 along +x; required).</source>
        <translation>相機姿態 X,Z,HEADING，單位為公尺與度（航向 0 朝 +z，90 朝 +x；必填）。</translation>
    </message>
    <message>
        <source>Simulated time in seconds: moves people, opens doors, sets the exposure gain and the noise (default 0).</source>
        <translation>模擬時間，單位秒：會移動行人、開門，並設定曝光增益與雜訊（預設 0）。</translation>
    </message>
    <message>
        <source>Image width in pixels (default: the world camera's; give --height too).</source>
        <translation>影像寬度，單位像素（預設：世界相機的設定；須同時指定 --height）。</translation>
    </message>
    <message>
        <source>Image height in pixels (with --width).</source>
        <translation>影像高度，單位像素（與 --width 一起使用）。</translation>
    </message>
    <message>
        <source>Render without sensor noise.</source>
        <translation>不加感測器雜訊進行繪製。</translation>
    </message>
    <message>
        <source>Write a colour image (default: the world camera's setting).</source>
        <translation>寫出彩色影像（預設：世界相機的設定）。</translation>
    </message>
    <message>
        <source>The image file to write (.png, .jpg, .pgm; required).</source>
        <translation>要寫出的影像檔（.png、.jpg、.pgm；必填）。</translation>
    </message>
    <message>
        <source>--pose: expected X,Z,HEADING (three numbers), got '%1'</source>
        <translation>--pose：應為 X,Z,HEADING（三個數字），得到「%1」</translation>
    </message>
    <message>
        <source>--width and --height go together</source>
        <translation>--width 與 --height 須一起指定</translation>
    </message>
    <message>
        <source>--out: cannot write images of type '%1' (use .png, .jpg or .pgm)</source>
        <translation>--out：無法寫出「%1」類型的影像（請使用 .png、.jpg 或 .pgm）</translation>
    </message>
    <message>
        <source>--world: %1</source>
        <translation>--world：%1</translation>
    </message>
    <message>
        <source>cannot encode the image as %1</source>
        <translation>無法將影像編碼為 %1</translation>
    </message>
    <message>
        <source>%1: %2x%3 at (%4 m, %5 m, %6°), t = %7 s</source>
        <translation>%1：%2x%3，位於 (%4 m, %5 m, %6°)，t = %7 s</translation>
    </message>
    <message>
        <source>--out: %1</source>
        <translation>--out：%1</translation>
    </message>
    <message>
        <source>--out: a .%1 file holds grey images; the frame is in colour (--color or the world's camera): use .png or .jpg</source>
        <translation>--out：.%1 檔案只能存放灰階影像；此影像為彩色（--color 或世界的相機）：請使用 .png 或 .jpg</translation>
    </message>
</context>
<context>
    <name>ReplayCommand</name>
    <message>
        <source>Replay a taught route in the simulator and report the waypoint errors.</source>
        <translation>在模擬器中重播已教導的路線，並回報各航點的誤差。</translation>
    </message>
    <message>
        <source>World file or builtin:NAME (default: the route's world).</source>
        <translation>世界檔案或 builtin:NAME（預設：路線所屬的世界）。</translation>
    </message>
    <message>
        <source>world</source>
        <translation>世界</translation>
    </message>
    <message>
        <source>Route folder (NAME.retrace).</source>
        <translation>路線資料夾（NAME.retrace）。</translation>
    </message>
    <message>
        <source>route</source>
        <translation>路線</translation>
    </message>
    <message>
        <source>method</source>
        <translation>方法</translation>
    </message>
    <message>
        <source>m/s</source>
        <translation>m/s</translation>
    </message>
    <message>
        <source>Start pose (default: where the route was taught from).</source>
        <translation>起始姿態（預設：教導路線時的起點）。</translation>
    </message>
    <message>
        <source>x,z,heading</source>
        <translation>x,z,航向</translation>
    </message>
    <message>
        <source>Seed of the odometry and sensor noise (default 1).</source>
        <translation>里程計與感測器雜訊的亂數種子（預設 1）。</translation>
    </message>
    <message>
        <source>n</source>
        <translation>n</translation>
    </message>
    <message>
        <source>Folder for report.json and telemetry.csv.</source>
        <translation>存放 report.json 與 telemetry.csv 的資料夾。</translation>
    </message>
    <message>
        <source>dir</source>
        <translation>資料夾</translation>
    </message>
    <message>
        <source>name=value</source>
        <translation>名稱=值</translation>
    </message>
    <message>
        <source>--param: %1</source>
        <translation>--param：%1</translation>
    </message>
    <message>
        <source>--start: expected X,Z,HEADING in metres and degrees, got '%1'</source>
        <translation>--start：應為以公尺與度表示的 X,Z,HEADING，得到「%1」</translation>
    </message>
    <message>
        <source>--world is required: the route names no world</source>
        <translation>必須指定 --world：路線未指定世界</translation>
    </message>
    <message>
        <source>success</source>
        <translation>成功</translation>
    </message>
    <message>
        <source>failed: %1</source>
        <translation>失敗：%1</translation>
    </message>
    <message>
        <source>duration %1 s, distance %2 m, collisions %3</source>
        <translation>耗時 %1 s，距離 %2 m，碰撞 %3 次</translation>
    </message>
    <message>
        <source>waypoint %1 (%2): not reached</source>
        <translation>航點 %1（%2）：未抵達</translation>
    </message>
    <message>
        <source>waypoint %1 (%2): lateral %3 cm, forward %4 cm, heading %5 deg, at %6 s</source>
        <translation>航點 %1（%2）：橫向 %3 cm，前向 %4 cm，航向 %5 度，於 %6 s</translation>
    </message>
    <message>
        <source>waypoint %1 (%2): reached at %3 s</source>
        <translation>航點 %1（%2）：於 %3 s 抵達</translation>
    </message>
    <message>
        <source>wrote %1 and %2</source>
        <translation>已寫出 %1 與 %2</translation>
    </message>
    <message>
        <source>Also record the run as a dataset in this new folder (docs/dataset-format.md), for replay-offline.</source>
        <translation>同時將這次執行錄製為資料集，存入這個新資料夾（docs/dataset-format.md），供 replay-offline 使用。</translation>
    </message>
    <message>
        <source>--record: %1</source>
        <translation>--record：%1</translation>
    </message>
    <message>
        <source>recorded %1 frames (%2 dropped) in %3</source>
        <translation>已錄製 %1 個影格（捨棄 %2 個），存於 %3</translation>
    </message>
    <message>
        <source>warning: the recording stopped: %1</source>
        <translation>警告：錄製已停止：%1</translation>
    </message>
    <message>
        <source>mvh (default), mvh-disp, evh or qvn (qvn needs a route taught with --method qvn).</source>
        <translation>mvh（預設）、mvh-disp、evh 或 qvn（qvn 需要以 --method qvn 教導的路線）。</translation>
    </message>
    <message>
        <source>Maximal replay speed of mvh, mvh-disp and evh (default 0.5, 0.5, 0.3); the fixed speed of qvn (default 0.1).</source>
        <translation>mvh、mvh-disp 與 evh 的最大重播速度（預設 0.5、0.5、0.3）；qvn 的固定速度（預設 0.1）。</translation>
    </message>
    <message>
        <source>Set a parameter of the method, e.g. arrival_dv_px=4 (repeatable).</source>
        <translation>設定方法的一個參數，例如 arrival_dv_px=4（可重複）。</translation>
    </message>
    <message>
        <source>--method: expected one of %1, got '%2'</source>
        <translation>--method：應為 %1 之一，得到「%2」</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message numerus="yes">
        <source>extracted the features of %n reference image(s) into the route's feature cache</source>
        <translation>
            <numerusform>已將 %n 張參考影像的特徵擷取到路線的特徵快取</numerusform>
        </translation>
    </message>
    <message>
        <source>%1: the world's camera does not suit the route: %2</source>
        <translation>%1：世界的相機不符合此路線：%2</translation>
    </message>
</context>
<context>
    <name>ReplayMethod</name>
    <message>
        <source>MVH: multi-waypoint visual homing (the paper)</source>
        <translation>MVH：多航點視覺歸航（本論文）</translation>
    </message>
    <message>
        <source>MVH with arrival by mean sqrt(du²+dv²) (the paper's ablation)</source>
        <translation>以 sqrt(du²+dv²) 平均值判定抵達的 MVH（論文的消融實驗）</translation>
    </message>
    <message>
        <source>EVH: epipole-based visual homing (baseline)</source>
        <translation>EVH：基於對極點的視覺歸航（基準方法）</translation>
    </message>
    <message>
        <source>QVN: qualitative visual navigation, funnel lanes (baseline; needs a QVN route)</source>
        <translation>QVN：定性視覺導航，漏斗車道（基準方法；需要 QVN 路線）</translation>
    </message>
    <message>
        <source>%1: the route was taught for QVN; teach it for MVH</source>
        <translation>%1：此路線是為 QVN 教導的；請為 MVH 教導</translation>
    </message>
    <message>
        <source>evh: the route was taught for QVN; teach it for MVH</source>
        <translation>evh：此路線是為 QVN 教導的；請為 MVH 教導</translation>
    </message>
    <message>
        <source>qvn: the route has no QVN milestones; teach it with 'retrace teach --method qvn'</source>
        <translation>qvn：路線沒有 QVN 里程碑；請以「retrace teach --method qvn」教導</translation>
    </message>
    <message>
        <source>qvn: %1 milestone segments for %2 milestones</source>
        <translation>qvn：%2 個里程碑有 %1 個里程碑區段</translation>
    </message>
    <message>
        <source>unknown method '%1' (known: %2)</source>
        <translation>未知的方法「%1」（已知：%2）</translation>
    </message>
    <message>
        <source>%1: %2 reference feature sets for %3 waypoints</source>
        <translation>%1：%3 個航點有 %2 組參考特徵</translation>
    </message>
    <message>
        <source>teaching.qvn_segments: expected the milestones as JSON text</source>
        <translation>teaching.qvn_segments：里程碑應為 JSON 文字</translation>
    </message>
</context>
<context>
    <name>ReplayOfflineCommand</name>
    <message>
        <source>Run the homing core over a recorded dataset without driving; write its telemetry.</source>
        <translation>不行駛，而是在錄製的資料集上執行歸航核心；寫出其遙測資料。</translation>
    </message>
    <message>
        <source>Recorded dataset folder (docs/dataset-format.md).</source>
        <translation>錄製的資料集資料夾（docs/dataset-format.md）。</translation>
    </message>
    <message>
        <source>dir</source>
        <translation>資料夾</translation>
    </message>
    <message>
        <source>Route folder (NAME.retrace).</source>
        <translation>路線資料夾（NAME.retrace）。</translation>
    </message>
    <message>
        <source>route</source>
        <translation>路線</translation>
    </message>
    <message>
        <source>mvh (default) or mvh-disp.</source>
        <translation>mvh（預設）或 mvh-disp。</translation>
    </message>
    <message>
        <source>method</source>
        <translation>方法</translation>
    </message>
    <message>
        <source>Accept a dataset camera of another resolution or calibration.</source>
        <translation>接受解析度或校正不同的資料集相機。</translation>
    </message>
    <message>
        <source>--method: expected mvh or mvh-disp, got '%1'</source>
        <translation>--method：應為 mvh 或 mvh-disp，得到「%1」</translation>
    </message>
    <message>
        <source>%1: the dataset holds no frames</source>
        <translation>%1：資料集中沒有影格</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>arrived at waypoint %1 at frame %2 (%3 s)</source>
        <translation>於第 %2 影格（%3 s）抵達航點 %1</translation>
    </message>
    <message>
        <source>%1 of %2 frames processed, final state %3</source>
        <translation>已處理 %2 個影格中的 %1 個，最終狀態 %3</translation>
    </message>
    <message>
        <source>Folder for telemetry.csv, arrivals.csv and the trajectories in TUM format (odometry.tum, ground_truth.tum).</source>
        <translation>存放 telemetry.csv、arrivals.csv 與 TUM 格式軌跡（odometry.tum、ground_truth.tum）的資料夾。</translation>
    </message>
    <message>
        <source>wrote %1</source>
        <translation>已寫出 %1</translation>
    </message>
</context>
<context>
    <name>ReplayReport</name>
    <message>
        <source>%1: missing</source>
        <translation>%1：缺少</translation>
    </message>
</context>
<context>
    <name>ReplayRoute</name>
    <message>
        <source>unknown replay method '%1'</source>
        <translation>未知的重播方法「%1」</translation>
    </message>
    <message>
        <source>The route %1 has no waypoints.</source>
        <translation>路線 %1 沒有航點。</translation>
    </message>
    <message>
        <source>The route %1 has no QVN milestones, which %2 needs. Teach a route for QVN with 'retrace teach --method qvn', or choose mvh, mvh-disp or evh.</source>
        <translation>路線 %1 沒有 %2 所需的 QVN 里程碑。請用「retrace teach --method qvn」教導 QVN 路線，或改選 mvh、mvh-disp 或 evh。</translation>
    </message>
    <message>
        <source>The route %1 was taught for QVN (milestones, no waypoints to home to), which %2 cannot replay. Choose qvn, or teach a route in Teach mode or with 'retrace teach'.</source>
        <translation>路線 %1 是為 QVN 教導的（只有里程碑，沒有可歸航的航點），%2 無法重播。請選 qvn，或在教導模式或用「retrace teach」教導路線。</translation>
    </message>
</context>
<context>
    <name>ReplayRun</name>
    <message>
        <source>stopped by a fault: %1</source>
        <translation>因故障而停止：%1</translation>
    </message>
    <message>
        <source>stopped by the operator</source>
        <translation>已由操作員停止</translation>
    </message>
    <message>
        <source>the camera did not open: %1</source>
        <translation>相機無法開啟：%1</translation>
    </message>
    <message>
        <source>the replay was abandoned</source>
        <translation>重播已中止</translation>
    </message>
    <message>
        <source>%1: the folder cannot be created</source>
        <translation>%1：無法建立資料夾</translation>
    </message>
    <message>
        <source>the camera gave no frame</source>
        <translation>相機沒有提供影格</translation>
    </message>
    <message>
        <source>the camera delivers no frames</source>
        <translation>攝影機沒有送出影像</translation>
    </message>
    <message>
        <source>lost at waypoint %1: %2</source>
        <translation>在航點 %1 迷失：%2</translation>
    </message>
    <message>
        <source>collision: %1</source>
        <translation>碰撞：%1</translation>
    </message>
    <message>
        <source>timed out after %1 s at waypoint %2</source>
        <translation>在航點 %2 經過 %1 s 後逾時</translation>
    </message>
    <message>
        <source>not every waypoint was reached</source>
        <translation>並非每個航點都已抵達</translation>
    </message>
</context>
<context>
    <name>ReplaySummary</name>
    <message>
        <source>&lt;b&gt;Route finished.&lt;/b&gt; </source>
        <translation>&lt;b&gt;路線完成。&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;The replay did not finish:&lt;/b&gt; %1. </source>
        <translation>&lt;b&gt;重播未完成：&lt;/b&gt;%1。</translation>
    </message>
    <message>
        <source>Duration %1 s, distance %2 m, %3 of %4 waypoints reached.</source>
        <translation>耗時 %1 s，距離 %2 m，抵達 %4 個航點中的 %3 個。</translation>
    </message>
    <message>
        <source>%1: %2/%3 cm</source>
        <translation>%1：%2/%3 cm</translation>
    </message>
    <message>
        <source>Errors (lateral/forward): %1</source>
        <translation>誤差（橫向/前向）：%1</translation>
    </message>
</context>
<context>
    <name>RigFactory</name>
    <message>
        <source>robot %1: %2</source>
        <translation>機器人 %1：%2</translation>
    </message>
    <message>
        <source>camera %1: %2</source>
        <translation>相機 %1：%2</translation>
    </message>
    <message>
        <source>robot %1 did not open: %2</source>
        <translation>無法開啟機器人 %1：%2</translation>
    </message>
    <message>
        <source>camera %1 did not open: %2</source>
        <translation>無法開啟相機 %1：%2</translation>
    </message>
    <message>
        <source>robot: %1</source>
        <translation>機器人：%1</translation>
    </message>
    <message>
        <source>robot %1 with camera %2: the simulator's camera only sees the simulated robot; use sim: for both, or a real robot with a real camera</source>
        <translation>機器人 %1 搭配相機 %2：模擬器的相機只看得到模擬的機器人；請兩者都用 sim:，或以真實機器人搭配真實相機</translation>
    </message>
</context>
<context>
    <name>RobotFactory</name>
    <message>
        <source>sim: takes no path, got '%1' in '%2'</source>
        <translation>sim: 不接受路徑，在「%2」中得到「%1」</translation>
    </message>
    <message>
        <source>'%1' needs a simulated world, and none is loaded</source>
        <translation>「%1」需要模擬世界，但尚未載入任何世界</translation>
    </message>
    <message>
        <source>'%1' names no serial port (e.g. %2:/dev/ttyUSB0)</source>
        <translation>「%1」未指定序列埠（例如 %2:/dev/ttyUSB0）</translation>
    </message>
    <message>
        <source>'%1' needs %2 (e.g. arduino:/dev/ttyACM0?ticks_per_m=1000&amp;base_m=0.3)</source>
        <translation>「%1」需要 %2（例如 arduino:/dev/ttyACM0?ticks_per_m=1000&amp;base_m=0.3）</translation>
    </message>
    <message>
        <source>bad value '%1' for %2 in '%3' (expected a number)</source>
        <translation>「%3」中 %2 的值「%1」無效（應為數字）</translation>
    </message>
    <message>
        <source>%1=%2 is out of range in '%3' (expected %4 to %5)</source>
        <translation>「%3」中的 %1=%2 超出範圍（應為 %4 到 %5）</translation>
    </message>
    <message>
        <source>bad value '%1' for %2 in '%3' (expected a whole number)</source>
        <translation>「%3」中 %2 的值「%1」無效（應為整數）</translation>
    </message>
    <message>
        <source>unknown key '%1' for %2: (known: %3)</source>
        <translation>%2 的未知鍵「%1」：（已知：%3）</translation>
    </message>
    <message>
        <source>'%1' is not a robot URI (expected scheme:path?key=value, e.g. sim: or create2:/dev/ttyUSB0)</source>
        <translation>「%1」不是機器人 URI（應為 scheme:path?key=value，例如 sim: 或 create2:/dev/ttyUSB0）</translation>
    </message>
    <message>
        <source>bad robot scheme '%1' in '%2'</source>
        <translation>「%2」中的機器人 scheme「%1」無效</translation>
    </message>
    <message>
        <source>bad query item '%1' in '%2' (expected key=value)</source>
        <translation>「%2」中的查詢項目「%1」無效（應為 key=value）</translation>
    </message>
    <message>
        <source>key '%1' given twice in '%2'</source>
        <translation>「%2」中的鍵「%1」重複指定</translation>
    </message>
    <message>
        <source>unknown robot scheme '%1' (known: %2)</source>
        <translation>未知的機器人 scheme「%1」（已知：%2）</translation>
    </message>
</context>
<context>
    <name>RouteCheckBenchmark</name>
    <message>
        <source>retrace route check %1 failed (exit %2)</source>
        <translation>retrace route check %1 失敗（結束碼 %2）</translation>
    </message>
</context>
<context>
    <name>RouteChecks</name>
    <message>
        <source>The camera intrinsics are missing or unusable (fx %1 px, fy %2 px, cx %3 px, cy %4 px for %5x%6): the replay cannot recover the direction to a waypoint. Calibrate the camera (Tools &gt; Calibrate camera) and teach again.</source>
        <translation>相機內參缺少或無法使用（fx %1 px、fy %2 px、cx %3 px、cy %4 px，影像 %5x%6）：重播無法求出前往航點的方向。請校正相機（工具 &gt; 校正相機）後重新教導。</translation>
    </message>
    <message>
        <source>The route has no waypoints.</source>
        <translation>路線沒有航點。</translation>
    </message>
    <message>
        <source>The route has no final waypoint: the replay will not align the heading at the end. Make waypoint %1 final.</source>
        <translation>路線沒有終點航點：重播結束時不會對齊朝向。請把航點 %1 設為終點。</translation>
    </message>
    <message>
        <source>Waypoints %1 and %2 share only %3 feature matches (MVH needs %4 to find the next waypoint): the robot will likely get lost here. Insert a waypoint between them, or retake one.</source>
        <translation>航點 %1 與 %2 之間只有 %3 個特徵匹配（MVH 需要 %4 個才能找到下一個航點）：機器人很可能在此迷路。請在兩者之間插入航點，或重拍其中一個。</translation>
    </message>
</context>
<context>
    <name>RouteCommand</name>
    <message>
        <source>Check a route folder (route check R) or list its waypoints (route info R).</source>
        <translation>檢查路線資料夾（route check R）或列出其航點（route info R）。</translation>
    </message>
    <message>
        <source>check: validate the route and print a summary; info: list the waypoints.</source>
        <translation>check：驗證路線並輸出摘要；info：列出航點。</translation>
    </message>
    <message>
        <source>The route folder (NAME.retrace).</source>
        <translation>路線資料夾（NAME.retrace）。</translation>
    </message>
    <message numerus="yes">
        <source>expected 'check ROUTE' or 'info ROUTE', got %n argument(s)</source>
        <translation>
            <numerusform>應為「check ROUTE」或「info ROUTE」，得到 %n 個引數</numerusform>
        </translation>
    </message>
    <message>
        <source>unknown action '%1'; expected check or info</source>
        <translation>未知的動作「%1」；應為 check 或 info</translation>
    </message>
    <message>
        <source>note: %1</source>
        <translation>注意：%1</translation>
    </message>
    <message>
        <source>route:         %1 (%2)</source>
        <translation>路線：         %1（%2）</translation>
    </message>
    <message>
        <source>created:       %1</source>
        <translation>建立時間：     %1</translation>
    </message>
    <message>
        <source>camera:        %1x%2 px, fx %3 px, fy %4 px, cx %5 px, cy %6 px, k1 %7, k2 %8</source>
        <translation>相機：         %1x%2 px，fx %3 px，fy %4 px，cx %5 px，cy %6 px，k1 %7，k2 %8</translation>
    </message>
    <message>
        <source>features:      %1</source>
        <translation>特徵：         %1</translation>
    </message>
    <message>
        <source>world:         %1</source>
        <translation>世界：         %1</translation>
    </message>
    <message>
        <source>teaching:      %1</source>
        <translation>教導：         %1</translation>
    </message>
    <message>
        <source>waypoints:     %1 (%2 intermediate, %3 stop, %4 final)</source>
        <translation>航點：         %1（中途 %2、停靠 %3、終點 %4）</translation>
    </message>
    <message>
        <source>taught length: %1 m (odometry), over %2 s</source>
        <translation>教導長度：     %1 m（里程計），歷時 %2 s</translation>
    </message>
    <message>
        <source>feature cache: empty (%1; built on first use)</source>
        <translation>特徵快取：     空（%1；首次使用時建立）</translation>
    </message>
    <message>
        <source>feature cache: %1 of %2 images (%3; parameters: %4)</source>
        <translation>特徵快取：     %2 張影像中的 %1 張（%3；參數：%4）</translation>
    </message>
    <message>
        <source>notes:         %1</source>
        <translation>備註：         %1</translation>
    </message>
    <message>
        <source>warning: the route has no final waypoint; a replay will not align the heading at its end</source>
        <translation>警告：路線沒有終點航點；重播時不會在終點對齊航向</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n waypoint(s)</source>
        <translation>
            <numerusform>%1：%n 個航點</numerusform>
        </translation>
    </message>
    <message>
        <source>odometry %1</source>
        <translation>里程計 %1</translation>
    </message>
    <message>
        <source>truth %1</source>
        <translation>真值 %1</translation>
    </message>
    <message>
        <source>t %1 s</source>
        <translation>t %1 s</translation>
    </message>
    <message>
        <source>poses are (x_m, z_m, heading_deg)</source>
        <translation>姿態為 (x_m, z_m, heading_deg)</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>warning: feature cache file %1; its features are computed again on first use</source>
        <translation>警告：特徵快取檔 %1；其特徵會在首次使用時重新計算</translation>
    </message>
    <message>
        <source>, p1 %1, p2 %2, k3 %3</source>
        <translation>，p1 %1，p2 %2，k3 %3</translation>
    </message>
    <message>
        <source>camera mount:  %1</source>
        <translation>相機安裝：  %1</translation>
    </message>
</context>
<context>
    <name>RouteJournal</name>
    <message>
        <source>the journal is already open</source>
        <translation>日誌已開啟</translation>
    </message>
    <message>
        <source>already exists; recover or discard it first</source>
        <translation>已存在；請先復原或捨棄</translation>
    </message>
    <message>
        <source>cannot create: %1</source>
        <translation>無法建立：%1</translation>
    </message>
    <message>
        <source>the journal is not open</source>
        <translation>日誌未開啟</translation>
    </message>
    <message>
        <source>the image cannot be encoded as PNG</source>
        <translation>無法將影像編碼為 PNG</translation>
    </message>
    <message>
        <source>cannot write: %1</source>
        <translation>無法寫入：%1</translation>
    </message>
    <message>
        <source>no such waypoint</source>
        <translation>沒有此航點</translation>
    </message>
    <message>
        <source>cannot remove %1: %2</source>
        <translation>無法移除 %1：%2</translation>
    </message>
    <message>
        <source>cannot remove: %1</source>
        <translation>無法移除：%1</translation>
    </message>
    <message numerus="yes">
        <source>recovered %n waypoint(s) from the autosave %1</source>
        <translation>
            <numerusform>已從自動儲存 %1 復原 %n 個航點</numerusform>
        </translation>
    </message>
    <message>
        <source>cannot create the folder</source>
        <translation>無法建立資料夾</translation>
    </message>
</context>
<context>
    <name>RouteJson</name>
    <message>
        <source>expected %1, got %2: waypoints must be listed in order with indices 0, 1, 2, ...</source>
        <translation>應為 %1，得到 %2：航點必須依序列出，索引為 0、1、2……</translation>
    </message>
    <message>
        <source>expected "intermediate", "stop" or "final", got "%1"</source>
        <translation>應為 "intermediate"、"stop" 或 "final"，得到 "%1"</translation>
    </message>
    <message>
        <source>expected a relative path inside the route folder, got "%1"</source>
        <translation>應為路線資料夾內的相對路徑，得到 "%1"</translation>
    </message>
    <message>
        <source>must be a finite number</source>
        <translation>必須是有限的數字</translation>
    </message>
    <message>
        <source>the image is empty</source>
        <translation>影像是空的</translation>
    </message>
    <message>
        <source>expected an 8-bit grey or BGR image, got %1 channel(s) of %2 bits</source>
        <translation>應為 8 位元灰階或 BGR 影像，得到 %1 個通道、每通道 %2 位元</translation>
    </message>
    <message>
        <source>the image is %1x%2 but the camera is %3x%4</source>
        <translation>影像為 %1x%2，但相機為 %3x%4</translation>
    </message>
    <message>
        <source>expected an ISO 8601 date and time such as "2024-05-01T12:00:00Z", got "%1"</source>
        <translation>應為 ISO 8601 日期時間，如 "2024-05-01T12:00:00Z"，得到 "%1"</translation>
    </message>
    <message>
        <source>expected "sift", "orb" or "akaze", got "%1"</source>
        <translation>應為 "sift"、"orb" 或 "akaze"，得到 "%1"</translation>
    </message>
    <message>
        <source>the route has no name</source>
        <translation>路線沒有名稱</translation>
    </message>
    <message>
        <source>not a valid date and time</source>
        <translation>不是有效的日期時間</translation>
    </message>
    <message>
        <source>the resolution %1x%2 is not positive</source>
        <translation>解析度 %1x%2 不是正值</translation>
    </message>
    <message>
        <source>must be positive, got %1</source>
        <translation>必須是正數，得到 %1</translation>
    </message>
    <message>
        <source>expected a number, string or boolean, got %1</source>
        <translation>應為數字、字串或布林值，得到 %1</translation>
    </message>
    <message>
        <source>the route has no waypoints</source>
        <translation>路線沒有航點</translation>
    </message>
    <message>
        <source>expected a time of 0 s or later, got %1</source>
        <translation>應為 0 s 或之後的時間，得到 %1</translation>
    </message>
    <message>
        <source>%1 s is earlier than the %2 s of waypoint %3; timestamps must not decrease</source>
        <translation>%1 s 早於航點 %3 的 %2 s；時間戳記不可遞減</translation>
    </message>
    <message>
        <source>only the last waypoint (waypoint %1) may be "final"</source>
        <translation>只有最後一個航點（航點 %1）可以是「final」</translation>
    </message>
    <message>
        <source>unknown mount source '%1' (use assumed, calibration, estimated or world)</source>
        <translation>未知的安裝來源「%1」（請用 assumed、calibration、estimated 或 world）</translation>
    </message>
    <message>
        <source>must be within ±%1°, got %2</source>
        <translation>必須在 ±%1° 以內，得到 %2</translation>
    </message>
</context>
<context>
    <name>RoutePrompts</name>
    <message numerus="yes">
        <source>The route checks found %n problem(s) that may make the replay fail.</source>
        <translation>
            <numerusform>路線檢查發現 %n 個可能導致重播失敗的問題。</numerusform>
        </translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>未儲存的變更</translation>
    </message>
    <message>
        <source>The route "%1" has unsaved changes.</source>
        <translation>路線「%1」有未儲存的變更。</translation>
    </message>
    <message>
        <source>Save them before going on?</source>
        <translation>繼續之前要儲存嗎？</translation>
    </message>
    <message>
        <source>Not saved</source>
        <translation>未儲存</translation>
    </message>
    <message>
        <source>Replay this route?</source>
        <translation>要重播這條路線嗎？</translation>
    </message>
    <message>
        <source>Replay anyway?</source>
        <translation>仍要重播嗎？</translation>
    </message>
</context>
<context>
    <name>RouteStorage</name>
    <message>
        <source>the route is missing and its backup %1 from an interrupted save cannot be moved back: %2</source>
        <translation>路線遺失，且無法將中斷的儲存所留下的備份 %1 移回：%2</translation>
    </message>
    <message>
        <source>%1: recovered the last good copy from the backup of an interrupted save</source>
        <translation>%1：已從中斷的儲存所留下的備份復原最後一份完好的副本</translation>
    </message>
    <message>
        <source>the route folder does not exist</source>
        <translation>路線資料夾不存在</translation>
    </message>
    <message>
        <source> (a backup exists: %1)</source>
        <translation>（存在備份：%1）</translation>
    </message>
    <message>
        <source> (an unfinished save left %1, which is not a complete route)</source>
        <translation>（未完成的儲存留下了 %1，它不是完整的路線）</translation>
    </message>
    <message>
        <source>not a folder; a route is a NAME.retrace folder with route.json and images/</source>
        <translation>不是資料夾；路線是一個含有 route.json 與 images/ 的 NAME.retrace 資料夾</translation>
    </message>
    <message>
        <source>%1: ignored %2, left by an interrupted save; the next save removes it</source>
        <translation>%1：已忽略中斷的儲存所留下的 %2；下次儲存時會將其移除</translation>
    </message>
    <message>
        <source>the file does not exist</source>
        <translation>檔案不存在</translation>
    </message>
    <message>
        <source>the image file "%1" does not exist</source>
        <translation>影像檔「%1」不存在</translation>
    </message>
    <message>
        <source>cannot save: the folder %1 does not exist</source>
        <translation>無法儲存：資料夾 %1 不存在</translation>
    </message>
    <message>
        <source>cannot save: a file of that name is in the way</source>
        <translation>無法儲存：已有同名的檔案</translation>
    </message>
    <message>
        <source>cannot remove %1, left by an interrupted save: %2</source>
        <translation>無法移除中斷的儲存所留下的 %1：%2</translation>
    </message>
    <message>
        <source>cannot remove %1: %2</source>
        <translation>無法移除 %1：%2</translation>
    </message>
    <message>
        <source>; the previous copy is unchanged</source>
        <translation>；先前的副本未變更</translation>
    </message>
    <message>
        <source>cannot create the temporary folder: %1</source>
        <translation>無法建立暫存資料夾：%1</translation>
    </message>
    <message>
        <source>cannot find a free temporary folder name</source>
        <translation>找不到可用的暫存資料夾名稱</translation>
    </message>
    <message>
        <source>cannot create: %1</source>
        <translation>無法建立：%1</translation>
    </message>
    <message>
        <source>cannot link or copy %1 here: %2</source>
        <translation>無法在此連結或複製 %1：%2</translation>
    </message>
    <message>
        <source>the image cannot be encoded as PNG</source>
        <translation>無法將影像編碼為 PNG</translation>
    </message>
    <message>
        <source>cannot write: %1</source>
        <translation>無法寫入：%1</translation>
    </message>
    <message>
        <source>cannot move the previous copy aside to %1: %2</source>
        <translation>無法將先前的副本移至 %1：%2</translation>
    </message>
    <message>
        <source>cannot move the new copy %1 into place: %2</source>
        <translation>無法將新副本 %1 移到定位：%2</translation>
    </message>
    <message>
        <source>; the previous copy is in %1 (%2) and the next load moves it back</source>
        <translation>；先前的副本位於 %1（%2），下次載入時會將其移回</translation>
    </message>
    <message>
        <source>cannot remove the previous copy %1: %2; the next save removes it</source>
        <translation>無法移除先前的副本 %1：%2；下次儲存時會將其移除</translation>
    </message>
    <message>
        <source>it holds other things and no route.json</source>
        <translation>其中有其他內容，且沒有 route.json</translation>
    </message>
    <message>
        <source>its route.json cannot be read: %1</source>
        <translation>其 route.json 無法讀取：%1</translation>
    </message>
    <message>
        <source>its route.json is not a route (%1)</source>
        <translation>其 route.json 不是路線（%1）</translation>
    </message>
    <message>
        <source>its contents cannot be listed</source>
        <translation>無法列出其內容</translation>
    </message>
    <message>
        <source>not a route folder: %1. A save replaces the whole folder, so only an empty folder or a route is replaced; choose another name</source>
        <translation>不是路線資料夾：%1。儲存會取代整個資料夾，因此只會取代空資料夾或路線；請選擇其他名稱</translation>
    </message>
    <message>
        <source>the image file "%1" leads outside the route folder (to %2); a route's images must be inside its folder</source>
        <translation>影像檔「%1」指向路線資料夾之外（%2）；路線的影像必須位於其資料夾內</translation>
    </message>
</context>
<context>
    <name>SerialDialect</name>
    <message>
        <source>%1 bad checksums, %2 bytes skipped so far</source>
        <translation>到目前為止有 %1 個錯誤的檢查碼，略過了 %2 個位元組</translation>
    </message>
</context>
<context>
    <name>SerialRobot</name>
    <message>
        <source>cannot open %1: %2</source>
        <translation>無法開啟 %1：%2</translation>
    </message>
    <message>
        <source>no valid data from the robot on %1 for %2 ms</source>
        <translation>%2 ms 內沒有收到 %1 上機器人的有效資料</translation>
    </message>
    <message>
        <source>the serial link on %1 is gone: %2</source>
        <translation>%1 上的序列連線已中斷：%2</translation>
    </message>
    <message>
        <source>the robot on %1 answers again; stopped until the operator resumes</source>
        <translation>%1 上的機器人恢復回應；將保持停止，直到操作員繼續</translation>
    </message>
    <message>
        <source>bad data from the robot on %1 (%2); skipped, reported once per connection</source>
        <translation>%1 上的機器人傳來錯誤資料（%2）；已略過，每次連線只回報一次</translation>
    </message>
    <message>
        <source>robot on %1: %2 (reported once per connection)</source>
        <translation>%1 上的機器人：%2（每次連線只回報一次）</translation>
    </message>
</context>
<context>
    <name>SimTeach</name>
    <message>
        <source>%1: the world has no route to teach</source>
        <translation>%1：世界中沒有可教導的路線</translation>
    </message>
    <message>
        <source>the camera did not open: %1</source>
        <translation>相機無法開啟：%1</translation>
    </message>
    <message>
        <source>the camera gave no frame</source>
        <translation>相機沒有提供影格</translation>
    </message>
    <message>
        <source>teaching stopped: %1</source>
        <translation>教導已停止：%1</translation>
    </message>
    <message>
        <source>teaching did not finish within %1 s of simulated time</source>
        <translation>教導未在模擬時間 %1 s 內完成</translation>
    </message>
</context>
<context>
    <name>StrictJson</name>
    <message>
        <source>nested deeper than %1 objects and arrays</source>
        <translation>物件與陣列的巢狀層級超過 %1 層</translation>
    </message>
    <message>
        <source>duplicate key "%1"</source>
        <translation>重複的鍵 "%1"</translation>
    </message>
    <message>
        <source> (first at line %1, column %2)</source>
        <translation>（首次出現於第 %1 行第 %2 欄）</translation>
    </message>
    <message>
        <source>a raw control character (byte 0x%1) in a %2</source>
        <translation>%2中有未跳脫的控制字元（位元組 0x%1）</translation>
    </message>
    <message>
        <source>a NUL character (\u0000) in a %1</source>
        <translation>%1中有 NUL 字元（\u0000）</translation>
    </message>
    <message>
        <source>key</source>
        <translation>鍵</translation>
    </message>
    <message>
        <source>string</source>
        <translation>字串</translation>
    </message>
    <message>
        <source>%1 at line %2, column %3</source>
        <translation>%1，位於第 %2 行第 %3 欄</translation>
    </message>
    <message>
        <source>not a JSON object</source>
        <translation>不是 JSON 物件</translation>
    </message>
</context>
<context>
    <name>Table1</name>
    <message>
        <source>MVH, taught by the scripted operator at 10 cm/s and 4°/s, replayed from the teaching start at up to 0.5 m/s; %1 trial(s) per route, seed %2. Largest waypoint error: the largest |lateral| or |forward| error over all waypoints.</source>
        <translation>MVH，由腳本操作員以 10 cm/s 與 4°/s 教導，從教導起點以最高 0.5 m/s 重播；每條路線 %1 次試驗，種子 %2。最大航點誤差：所有航點中最大的 |橫向| 或 |前向| 誤差。</translation>
    </message>
</context>
<context>
    <name>Table2</name>
    <message>
        <source>the taught route has no waypoint</source>
        <translation>教導的路線沒有航點</translation>
    </message>
    <message>
        <source>%1 trials, seed %2. Start: lateral offset within ±0.5 m, forward 1.0–2.0 m behind the waypoint, heading within ±15°, a new scene seed per trial. Success: the replay finished and the final position is within 17 cm. Means of |error| over the successful trials.</source>
        <translation>%1 次試驗，種子 %2。起點：橫向偏移 ±0.5 m 以內，位於航點後方 1.0–2.0 m，航向 ±15° 以內，每次試驗使用新的場景種子。成功：重播完成且最終位置在 17 cm 以內。成功試驗的 |誤差| 平均值。</translation>
    </message>
    <message>
        <source>Per-trial results are in table2.json; the plot is table2-errors.png.</source>
        <translation>各次試驗的結果在 table2.json；圖表為 table2-errors.png。</translation>
    </message>
</context>
<context>
    <name>Table3</name>
    <message>
        <source>teaching failed: %1</source>
        <translation>教導失敗：%1</translation>
    </message>
    <message>
        <source>MVH route %1 m (%2 waypoints), QVN route %3 m (%4 milestones, corners rounded on %5 m). %6 trials per cell, seed %7, start offsets within ±5 cm and ±2°. MVH takes the speed as its maximum, QVN as its fixed speed. Errors at the final waypoint, in its frame; failures: the replay did not finish or ended more than 17 cm away.</source>
        <translation>MVH 路線 %1 m（%2 個航點），QVN 路線 %3 m（%4 個里程碑，轉角以 %5 m 圓化）。每格 %6 次試驗，種子 %7，起點偏移在 ±5 cm 與 ±2° 以內。MVH 將速度視為上限，QVN 視為固定速度。誤差為最終航點處、在其座標系中的誤差；失敗：重播未完成，或結束時相距超過 17 cm。</translation>
    </message>
    <message>
        <source>Per-trial results and failure reasons are in table3.json.</source>
        <translation>各次試驗的結果與失敗原因在 table3.json。</translation>
    </message>
</context>
<context>
    <name>TeachCommand</name>
    <message>
        <source>Teach a simulated world's route with the scripted operator and save it.</source>
        <translation>以腳本操作員教導模擬世界的路線並儲存。</translation>
    </message>
    <message>
        <source>World file or builtin:NAME.</source>
        <translation>世界檔案或 builtin:NAME。</translation>
    </message>
    <message>
        <source>world</source>
        <translation>世界</translation>
    </message>
    <message>
        <source>Route folder to write (NAME.retrace).</source>
        <translation>要寫出的路線資料夾（NAME.retrace）。</translation>
    </message>
    <message>
        <source>route</source>
        <translation>路線</translation>
    </message>
    <message>
        <source>Teaching speed (default 0.1).</source>
        <translation>教導速度（預設 0.1）。</translation>
    </message>
    <message>
        <source>m/s</source>
        <translation>m/s</translation>
    </message>
    <message>
        <source>Teaching turn rate (default 4).</source>
        <translation>教導時的轉向速率（預設 4）。</translation>
    </message>
    <message>
        <source>deg/s</source>
        <translation>度/s</translation>
    </message>
    <message>
        <source>sift (default), orb or akaze.</source>
        <translation>sift（預設）、orb 或 akaze。</translation>
    </message>
    <message>
        <source>type</source>
        <translation>類型</translation>
    </message>
    <message>
        <source>Seed of the odometry noise (default 1).</source>
        <translation>里程計雜訊的亂數種子（預設 1）。</translation>
    </message>
    <message>
        <source>n</source>
        <translation>n</translation>
    </message>
    <message>
        <source>--features: expected sift, orb or akaze, got '%1'</source>
        <translation>--features：應為 sift、orb 或 akaze，得到「%1」</translation>
    </message>
    <message>
        <source>saved %1</source>
        <translation>已儲存 %1</translation>
    </message>
    <message>
        <source>mvh (default: waypoints for mvh, mvh-disp and evh) or qvn (milestones every 0.8 s with KLT corners, corners rounded).</source>
        <translation>mvh（預設：供 mvh、mvh-disp 與 evh 使用的航點）或 qvn（每 0.8 s 一個里程碑，使用 KLT 角點，轉角圓化）。</translation>
    </message>
    <message>
        <source>method</source>
        <translation>方法</translation>
    </message>
    <message>
        <source>--method: expected mvh or qvn, got '%1'</source>
        <translation>--method：應為 mvh 或 qvn，得到「%1」</translation>
    </message>
    <message>
        <source>--out: %1</source>
        <translation>--out：%1</translation>
    </message>
    <message numerus="yes">
        <source>taught %n waypoint(s) (%1 intermediate, %2 stop, %3 final), %4 m, in %5 s of simulated time</source>
        <translation>
            <numerusform>已教導 %n 個航點（中途 %1、停靠 %2、終點 %3），%4 m，耗時模擬時間 %5 s</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>TeachMount</name>
    <message>
        <source>camera mount not estimated from %1 keyframes (%2 pairs): %3; the route keeps the camera's mount (pitch %4°, roll %5°, %6)</source>
        <translation>未能從 %1 張關鍵影格（%2 組）估計相機安裝：%3；路線保留相機的安裝（俯仰 %4°，側傾 %5°，%6）</translation>
    </message>
    <message>
        <source>camera mount estimated from %1 keyframes: pitch %2°, roll %3° (±%4°; %5 turns, %6 travels, %7 constraints dropped)</source>
        <translation>由 %1 張關鍵影格估計相機安裝：俯仰 %2°，側傾 %3°（±%4°；%5 次轉彎，%6 段移動，捨棄 %7 個約束）</translation>
    </message>
    <message>
        <source>the calibration's camera mount (pitch %1°, roll %2°) differs from the one the teaching run shows (pitch %3°, roll %4°) by %5°: the route keeps the calibration's; check camera_pitch_deg and camera_roll_deg</source>
        <translation>校正檔的相機安裝（俯仰 %1°，側傾 %2°）與教導過程顯示的（俯仰 %3°，側傾 %4°）相差 %5°：路線保留校正檔的；請檢查 camera_pitch_deg 與 camera_roll_deg</translation>
    </message>
</context>
<context>
    <name>TelemetryCsv</name>
    <message>
        <source>%1: line 1: not a Retrace telemetry header</source>
        <translation>%1：第 1 行：不是 Retrace 遙測資料的標頭</translation>
    </message>
    <message>
        <source>%1: line %2: %3</source>
        <translation>%1：第 %2 行：%3</translation>
    </message>
    <message>
        <source>expected %1 columns, got %2</source>
        <translation>應有 %1 欄，得到 %2 欄</translation>
    </message>
    <message>
        <source>state: unknown state '%1'</source>
        <translation>state：未知的狀態「%1」</translation>
    </message>
    <message>
        <source>a number could not be read</source>
        <translation>無法讀取數字</translation>
    </message>
    <message>
        <source>%1: cannot be written: %2; the partial file was removed</source>
        <translation>%1：無法寫入：%2；已移除不完整的檔案</translation>
    </message>
</context>
<context>
    <name>TextureGenerator</name>
    <message>
        <source>%1: cannot read the image: %2</source>
        <translation>%1：無法讀取影像：%2</translation>
    </message>
</context>
<context>
    <name>TrialPool</name>
    <message>
        <source>elapsed %1</source>
        <translation>已用時間 %1</translation>
    </message>
    <message>
        <source>ETA %1</source>
        <translation>預估剩餘 %1</translation>
    </message>
    <message>
        <source>%1: %2/%3 trials done, %4 elapsed</source>
        <translation>%1：已完成 %2/%3 次試驗，已用時間 %4</translation>
    </message>
</context>
<context>
    <name>Unseen</name>
    <message>
        <source>MVH in %1 generated buildings (run seed %2): each taught once by the scripted operator at 10 cm/s, replayed in the teaching conditions and under changed ones (exposure gain ×0.5–1.5, boxes moved or added, more people). Success: the replay finished with every waypoint within 17 cm (|lateral| and |forward|).</source>
        <translation>MVH 在 %1 棟生成的建築中（執行種子 %2）：每棟由腳本操作員以 10 cm/s 示教一次，在示教條件及改變的條件下重播（曝光增益 ×0.5–1.5、箱子移動或增加、更多人）。成功：重播完成且每個航點都在 17 cm 以內（|橫向| 與 |前向|）。</translation>
    </message>
    <message>
        <source>Taught conditions: %1 of %2 within 17 cm (%3 %), %4 within 10 cm (%5 %). Changed conditions: %6 within 17 cm (%7 %).</source>
        <translation>示教條件：%2 中有 %1 在 17 cm 以內（%3 %），%4 在 10 cm 以內（%5 %）。改變的條件：%6 在 17 cm 以內（%7 %）。</translation>
    </message>
</context>
<context>
    <name>VideoFileCamera</name>
    <message>
        <source>%1: no such file</source>
        <translation>%1：沒有此檔案</translation>
    </message>
    <message>
        <source>%1: not a readable video: %2</source>
        <translation>%1：不是可讀取的影片：%2</translation>
    </message>
    <message>
        <source>%1: not a readable video file</source>
        <translation>%1：不是可讀取的影片檔</translation>
    </message>
    <message>
        <source>%1: frame %2 cannot be decoded: %3</source>
        <translation>%1：無法解碼第 %2 個影格：%3</translation>
    </message>
    <message>
        <source>%1: truncated or corrupt: the video ended after %2 of its %3 frames</source>
        <translation>%1：檔案截斷或損毀：影片在 %3 個影格中的第 %2 個後結束</translation>
    </message>
</context>
<context>
    <name>ViewWarnings</name>
    <message>
        <source>Waypoint %1 sees only %2 features (a blank wall?): the replay cannot find it by sight and will drive to it on odometry. Stop earlier, while the view is richer, face something with texture, or add a waypoint before it.</source>
        <translation>航點 %1 只看到 %2 個特徵（空白的牆？）：重播無法以視覺找到它，將依里程計駛向它。請在視野較豐富時提早停下、面向有紋理的東西，或在它之前加一個航點。</translation>
    </message>
    <message>
        <source>Waypoint %1 looks like waypoint %2 (%3 matches): the replay may take one for the other. Face something that tells them apart, or add a waypoint between them.</source>
        <translation>航點 %1 看起來像航點 %2（%3 個匹配）：重播可能把其中一個當成另一個。請面向能區分它們的東西，或在兩者之間加一個航點。</translation>
    </message>
</context>
<context>
    <name>WheelTravelFilter</name>
    <message>
        <source>implausible encoder reading %1 %2: the wheels would have moved %3 m and %4 m in %5 s, faster than %6 m/s; not integrated</source>
        <translation>不合理的編碼器讀數 %1 %2：車輪將在 %5 秒內移動 %3 公尺和 %4 公尺，快於 %6 公尺/秒；不予積分</translation>
    </message>
</context>
<context>
    <name>WorldCommand</name>
    <message>
        <source>The world file or builtin:NAME (check).</source>
        <translation>世界檔案或 builtin:NAME（check）。</translation>
    </message>
    <message>
        <source>list takes no argument</source>
        <translation>list 不接受引數</translation>
    </message>
    <message>
        <source>unexpected argument '%1'</source>
        <translation>非預期的引數「%1」</translation>
    </message>
    <message>
        <source>give the world once, as argument or with --world</source>
        <translation>世界只能指定一次，以引數或以 --world 指定</translation>
    </message>
    <message>
        <source>%1 needs a world: FILE or builtin:NAME</source>
        <translation>%1 需要一個世界：FILE 或 builtin:NAME</translation>
    </message>
    <message>
        <source>world: %1 (%2)</source>
        <translation>世界：%1（%2）</translation>
    </message>
    <message>
        <source>walls: %1, boxes: %2, actors: %3, doors: %4, markers: %5, lighting keys: %6</source>
        <translation>牆：%1，箱子：%2，人物：%3，門：%4，標記：%5，光照關鍵點：%6</translation>
    </message>
    <message>
        <source>route: %1 m, waypoints: %2, start (%3, %4) heading %5 deg</source>
        <translation>路線：%1 m，航點：%2，起點 (%3, %4)，航向 %5 度</translation>
    </message>
    <message>
        <source>route: none</source>
        <translation>路線：無</translation>
    </message>
    <message>
        <source>bounding box: x %1 .. %2 m, z %3 .. %4 m (%5 x %6 m)</source>
        <translation>邊界框：x %1 .. %2 m，z %3 .. %4 m（%5 x %6 m）</translation>
    </message>
    <message>
        <source>camera: %1x%2 px, %3 x %4 deg; ceiling %5 m</source>
        <translation>相機：%1x%2 px，%3 x %4 度；天花板 %5 m</translation>
    </message>
    <message>
        <source> (route %1 m, waypoints: %2)</source>
        <translation>（路線 %1 m，航點：%2）</translation>
    </message>
    <message>
        <source>map needs --out FILE.png</source>
        <translation>map 需要 --out FILE.png</translation>
    </message>
    <message>
        <source>%1: the map is written as PNG; name it *.png</source>
        <translation>%1：地圖以 PNG 寫出；請命名為 *.png</translation>
    </message>
    <message>
        <source>the map would be %1x%2 px (at most %3 on a side); lower --scale-px-per-m</source>
        <translation>地圖會是 %1x%2 px（每邊最多 %3）；請降低 --scale-px-per-m</translation>
    </message>
    <message>
        <source>could not encode the map as PNG</source>
        <translation>無法將地圖編碼為 PNG</translation>
    </message>
    <message>
        <source>wrote %1 (%2x%3 px)</source>
        <translation>已寫出 %1（%2x%3 px）</translation>
    </message>
    <message>
        <source>The world: FILE or builtin:NAME.</source>
        <translation>世界：FILE 或 builtin:NAME。</translation>
    </message>
    <message>
        <source>world</source>
        <translation>世界</translation>
    </message>
    <message>
        <source>file</source>
        <translation>檔案</translation>
    </message>
    <message>
        <source>Pixels per metre of the map (default 40).</source>
        <translation>地圖每公尺的像素數（預設 40）。</translation>
    </message>
    <message>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <source>Check a world file, list the built-in worlds, draw a map of a world or generate a random one.</source>
        <translation>檢查世界檔、列出內建世界、繪製世界地圖或生成隨機世界。</translation>
    </message>
    <message>
        <source>check FILE|builtin:NAME: validate and summarise a world; list: the built-in worlds; map: draw a top-down map; generate: a random building with a route (--seed, --out).</source>
        <translation>check 檔案|builtin:名稱：驗證並摘要一個世界；list：內建世界；map：繪製俯視地圖；generate：帶路線的隨機建築（--seed、--out）。</translation>
    </message>
    <message>
        <source>give an action: check, list, map or generate</source>
        <translation>請給一個動作：check、list、map 或 generate</translation>
    </message>
    <message>
        <source>generate takes no argument</source>
        <translation>generate 不接受引數</translation>
    </message>
    <message>
        <source>unknown action '%1' (expected check, list, map or generate)</source>
        <translation>未知的動作「%1」（應為 check、list、map 或 generate）</translation>
    </message>
    <message>
        <source>generate needs --out FILE.json</source>
        <translation>generate 需要 --out 檔案.json</translation>
    </message>
    <message>
        <source>generate needs --seed N</source>
        <translation>generate 需要 --seed N</translation>
    </message>
    <message>
        <source>wrote %1: %2</source>
        <translation>已寫入 %1：%2</translation>
    </message>
    <message>
        <source>%1 turns, %2 walls, %3 doors, %4 boxes, %5 people; camera pitch %6 deg, roll %7 deg, k1 %8</source>
        <translation>%1 個轉彎、%2 面牆、%3 扇門、%4 個箱子、%5 個人；相機俯仰 %6°、滾轉 %7°、k1 %8</translation>
    </message>
    <message>
        <source>Where to write the map (PNG) or the generated world (JSON).</source>
        <translation>地圖（PNG）或生成的世界（JSON）寫入的位置。</translation>
    </message>
    <message>
        <source>generate: the world's seed (0 to 4294967295).</source>
        <translation>generate：世界的種子（0 至 4294967295）。</translation>
    </message>
    <message>
        <source>generate: the folder of the wall photos (default: opencv-doc's examples).</source>
        <translation>generate：牆面照片的資料夾（預設：opencv-doc 的範例）。</translation>
    </message>
    <message>
        <source>dir</source>
        <translation>資料夾</translation>
    </message>
</context>
<context>
    <name>WorldGenerator</name>
    <message>
        <source>%1: no such photo (scripts/install-deps.sh installs opencv-doc's photos)</source>
        <translation>%1：沒有這張照片（scripts/install-deps.sh 會安裝 opencv-doc 的照片）</translation>
    </message>
</context>
<context>
    <name>WorldLoader</name>
    <message>
        <source>must not be empty</source>
        <translation>不可為空</translation>
    </message>
    <message>
        <source>repeat_of is allowed on a wall's texture only</source>
        <translation>只有牆的材質可使用 repeat_of</translation>
    </message>
    <message>
        <source>a texture with repeat_of takes no other key (it is a copy of the other wall's texture)</source>
        <translation>含 repeat_of 的材質不接受其他鍵（它是另一面牆材質的副本）</translation>
    </message>
    <message>
        <source>unknown texture kind "%1" (expected one of: %2)</source>
        <translation>未知的材質種類 "%1"（應為下列之一：%2）</translation>
    </message>
    <message>
        <source>path is only for textures of kind "image"</source>
        <translation>path 只適用於種類為 "image" 的材質</translation>
    </message>
    <message>
        <source>image file %1 does not exist</source>
        <translation>影像檔 %1 不存在</translation>
    </message>
    <message>
        <source>%1 m is not below the ceiling (%2 m)</source>
        <translation>%1 m 不在天花板（%2 m）之下</translation>
    </message>
    <message>
        <source>%1 m is above the ceiling (%2 m)</source>
        <translation>%1 m 高於天花板（%2 m）</translation>
    </message>
    <message>
        <source>the wall has no length (to equals from)</source>
        <translation>這面牆沒有長度（to 等於 from）</translation>
    </message>
    <message>
        <source>wall %1 does not exist (the world has %2 walls)</source>
        <translation>牆 %1 不存在（世界中有 %2 面牆）</translation>
    </message>
    <message>
        <source>a wall cannot repeat its own texture</source>
        <translation>牆不能重複使用自己的材質</translation>
    </message>
    <message>
        <source>wall %1 itself repeats wall %2; name wall %2 here (no chains of repeat_of)</source>
        <translation>牆 %1 本身重複了牆 %2；請在此指定牆 %2（repeat_of 不可串接）</translation>
    </message>
    <message>
        <source>unknown actor kind "%1" (expected: person)</source>
        <translation>未知的人物種類 "%1"（應為：person）</translation>
    </message>
    <message>
        <source>expected at least one point</source>
        <translation>至少需要一個點</translation>
    </message>
    <message>
        <source>the door (from %1 m to %2 m along the wall) does not fit in wall %3, which is %4 m long</source>
        <translation>門（沿牆從 %1 m 到 %2 m）放不進長 %4 m 的牆 %3</translation>
    </message>
    <message>
        <source>%1 m is higher than wall %2 (%3 m)</source>
        <translation>%1 m 高於牆 %2（%3 m）</translation>
    </message>
    <message>
        <source>the door overlaps doors[%1] on wall %2</source>
        <translation>此門與牆 %2 上的 doors[%1] 重疊</translation>
    </message>
    <message>
        <source>times must increase: %1 s is not after the previous key's %2 s</source>
        <translation>時間必須遞增：%1 s 不晚於前一個關鍵點的 %2 s</translation>
    </message>
    <message>
        <source>the first waypoint is the start position</source>
        <translation>第一個航點就是起始位置</translation>
    </message>
    <message>
        <source>repeats the previous waypoint</source>
        <translation>與前一個航點重複</translation>
    </message>
    <message>
        <source>expected at least one waypoint</source>
        <translation>至少需要一個航點</translation>
    </message>
    <message>
        <source>no built-in world of this name (there are: %1)</source>
        <translation>沒有這個名稱的內建世界（現有：%1）</translation>
    </message>
    <message>
        <source>no such file</source>
        <translation>沒有此檔案</translation>
    </message>
    <message>
        <source>%1 elements, more than a world may have (at most %2; see "Limits" in docs/world-format.md)</source>
        <translation>%1 個元素，超過世界允許的數量（最多 %2；見 docs/world-format.md 中的 "Limits"）</translation>
    </message>
    <message>
        <source>more textures of kind "image" than a world may have (at most %1; see "Limits" in docs/world-format.md)</source>
        <translation>種類為 "image" 的材質超過世界允許的數量（最多 %1；見 docs/world-format.md 中的 "Limits"）</translation>
    </message>
    <message>
        <source>%1 is not an image file that can be read: %2</source>
        <translation>%1 不是可讀取的影像檔：%2</translation>
    </message>
</context>
<context>
    <name>WriteFailure</name>
    <message>
        <source>disk full</source>
        <translation>磁碟已滿</translation>
    </message>
    <message>
        <source>the data could not be written</source>
        <translation>無法寫入資料</translation>
    </message>
</context>
<context>
    <name>retrace::sim::SimRobot</name>
    <message>
        <source>collision with %1 at (%2, %3)</source>
        <translation>在 (%2, %3) 與 %1 碰撞</translation>
    </message>
    <message>
        <source>link to the simulated robot lost</source>
        <translation>與模擬機器人的連線中斷</translation>
    </message>
</context>
<context>
    <name>retrace::sim::SimRobotLink</name>
    <message>
        <source>the simulation behind %1 is gone</source>
        <translation>%1 背後的模擬已不存在</translation>
    </message>
</context>
<context>
    <name>retrace::ui::CalibrationCapturePage</name>
    <message>
        <source>Capture views of the board</source>
        <translation>擷取棋盤的視角</translation>
    </message>
    <message>
        <source>Show the whole chessboard at different places, distances and tilts; capture a view whenever its corners are drawn. Fill the coverage map.</source>
        <translation>在不同位置、距離與傾斜角度展示整個棋盤；每當角點被畫出時就擷取一個視角。請填滿覆蓋率地圖。</translation>
    </message>
    <message>
        <source>Waiting for the camera…</source>
        <translation>正在等待相機…</translation>
    </message>
    <message>
        <source>&amp;Capture view</source>
        <translation>擷取視角(&amp;C)</translation>
    </message>
    <message>
        <source>Coverage</source>
        <translation>覆蓋率</translation>
    </message>
    <message>
        <source>Next &amp;image</source>
        <translation>下一張影像(&amp;I)</translation>
    </message>
    <message>
        <source>Skip this frame of the recording</source>
        <translation>略過錄影的這一幀</translation>
    </message>
    <message>
        <source>Capture &amp;all images</source>
        <translation>擷取所有影像(&amp;A)</translation>
    </message>
    <message>
        <source>Capture this and every remaining frame that shows the board</source>
        <translation>擷取這一幀以及其餘每一幀顯示棋盤的影像</translation>
    </message>
</context>
<context>
    <name>retrace::ui::CalibrationResultPage</name>
    <message>
        <source>Calibration result</source>
        <translation>校正結果</translation>
    </message>
    <message>
        <source>View</source>
        <translation>視角</translation>
    </message>
    <message>
        <source>Error (px)</source>
        <translation>誤差（px）</translation>
    </message>
    <message>
        <source>&amp;Save and attach to the camera</source>
        <translation>儲存並套用到相機(&amp;S)</translation>
    </message>
    <message>
        <source>Calibration file:</source>
        <translation>校正檔：</translation>
    </message>
    <message>
        <source>The calibration failed: %1</source>
        <translation>校正失敗：%1</translation>
    </message>
    <message>
        <source>RMS reprojection error %1 px over %2 views (%3×%4)
fx %5 px, fy %6 px, cx %7 px, cy %8 px</source>
        <translation>RMS 重投影誤差 %1 px，共 %2 個視角（%3×%4）
fx %5 px，fy %6 px，cx %7 px，cy %8 px</translation>
    </message>
    <message>
        <source>bad view</source>
        <translation>不良視角</translation>
    </message>
    <message>
        <source>Saved. The camera is now %1</source>
        <translation>已儲存。相機現在為 %1</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>未儲存：%1</translation>
    </message>
    <message>
        <source>Good: below 0.5 px RMS, over many views that cover the image at different tilts.</source>
        <translation>良好：RMS 低於 0.5 px，且許多視角以不同傾斜涵蓋影像。</translation>
    </message>
    <message numerus="yes">
        <source>%n view(s), covering %1% of the image, the board's tilt differing by up to %2°.</source>
        <translation>
            <numerusform>%n 個視角，涵蓋影像的 %1%，棋盤傾斜相差最多 %2°。</numerusform>
        </translation>
    </message>
    <message>
        <source>&lt;b&gt;Good:&lt;/b&gt; %1</source>
        <translation>&lt;b&gt;良好：&lt;/b&gt;%1</translation>
    </message>
    <message numerus="yes">
        <source>%n view(s) flagged bad below: capturing them again may lower the error.</source>
        <translation>
            <numerusform>下方有 %n 個視角被標為不良：重新擷取可能降低誤差。</numerusform>
        </translation>
    </message>
    <message>
        <source>&lt;b&gt;Do not trust this calibration yet:&lt;/b&gt; %1</source>
        <translation>&lt;b&gt;暫時不要信任此校正：&lt;/b&gt;%1</translation>
    </message>
    <message>
        <source>The RMS reprojection error is %1 px (below 0.5 px is good): drop the bad views or capture sharper ones.</source>
        <translation>RMS 重投影誤差為 %1 px（低於 0.5 px 為良好）：請捨棄不良視角或擷取更清晰的影像。</translation>
    </message>
    <message>
        <source>Go back and capture more views.</source>
        <translation>請返回並擷取更多視角。</translation>
    </message>
</context>
<context>
    <name>retrace::ui::CalibrationWizard</name>
    <message>
        <source>Calibrate the camera</source>
        <translation>校正相機</translation>
    </message>
    <message>
        <source>Hold the %1×%2 board in front of the camera.</source>
        <translation>將 %1×%2 的棋盤拿到相機前方。</translation>
    </message>
    <message>
        <source>Board found: capture this view.</source>
        <translation>已找到棋盤：請擷取此視角。</translation>
    </message>
    <message>
        <source>No board in view. Show the whole board, tilted a little.</source>
        <translation>畫面中沒有棋盤。請展示整個棋盤，並稍微傾斜。</translation>
    </message>
    <message>
        <source>The board is not in view: nothing captured.</source>
        <translation>棋盤不在畫面中：未擷取任何內容。</translation>
    </message>
    <message>
        <source>view %1</source>
        <translation>視角 %1</translation>
    </message>
    <message>
        <source>The board was lost in this frame: nothing captured.</source>
        <translation>此影格中棋盤遺失：未擷取任何內容。</translation>
    </message>
    <message numerus="yes">
        <source>%n view(s) captured; %1% of the image covered.</source>
        <translation>
            <numerusform>已擷取 %n 個視角；已覆蓋影像的 %1%。</numerusform>
        </translation>
    </message>
    <message>
        <source>There is no calibration to save yet.</source>
        <translation>目前還沒有可儲存的校正。</translation>
    </message>
    <message>
        <source>Step through the recording: capture each view that shows the whole %1×%2 board.</source>
        <translation>逐幀瀏覽錄影：擷取每個顯示完整 %1×%2 棋盤的視角。</translation>
    </message>
    <message numerus="yes">
        <source>The recording has no more frames; %n view(s) captured.</source>
        <translation>
            <numerusform>錄影已沒有更多影格；已擷取 %n 個視角。</numerusform>
        </translation>
    </message>
    <message>
        <source>Image %1 of %2: </source>
        <translation>影像 %1／%2：</translation>
    </message>
    <message>
        <source>Frame %1: </source>
        <translation>影格 %1：</translation>
    </message>
    <message>
        <source>no board in this frame; go on to the next one.</source>
        <translation>此影格中沒有棋盤；請前往下一幀。</translation>
    </message>
    <message>
        <source>this frame is view %1 already.</source>
        <translation>此影格已是視角 %1。</translation>
    </message>
    <message>
        <source>This frame is view %1 already: nothing captured. Wait for a new frame.</source>
        <translation>此影格已是視角 %1：未擷取任何內容。請等待新的影格。</translation>
    </message>
    <message numerus="yes">
        <source>Captured %n view(s) from the rest of the recording; </source>
        <translation>
            <numerusform>已從錄影的其餘部分擷取 %n 個視角；</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n view(s) in all, %1% of the image covered.</source>
        <translation>
            <numerusform>共 %n 個視角，涵蓋影像的 %1%。</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>retrace::ui::ConnectionDialog</name>
    <message>
        <source>Connect</source>
        <translation>連線</translation>
    </message>
    <message>
        <source>World file…</source>
        <translation>世界檔案…</translation>
    </message>
    <message>
        <source>Known schemes: %1</source>
        <translation>已知的 scheme：%1</translation>
    </message>
    <message>
        <source>Simulated world:</source>
        <translation>模擬世界：</translation>
    </message>
    <message>
        <source>Robot:</source>
        <translation>機器人：</translation>
    </message>
    <message>
        <source>Camera:</source>
        <translation>相機：</translation>
    </message>
    <message>
        <source>World file</source>
        <translation>世界檔案</translation>
    </message>
    <message>
        <source>Worlds (*.json);;All files (*)</source>
        <translation>世界 (*.json);;所有檔案 (*)</translation>
    </message>
    <message>
        <source>Use sim: for both to drive the simulated world. A real robot (%1) needs a real camera (device:, file:, images:); docs/hardware.md explains the URIs and the wiring. OK opens the robot and the camera once to check them.</source>
        <translation>兩者皆使用 sim: 以驅動模擬世界。真實機器人（%1）需要真實攝影機（device:、file:、images:）；docs/hardware.md 說明 URI 與接線。按「確定」會開啟機器人和攝影機一次以檢查它們。</translation>
    </message>
    <message>
        <source>Not connected: %1</source>
        <translation>未連線：%1</translation>
    </message>
    <message>
        <source>Not connected (robot %1, camera %2): %3</source>
        <translation>未連線（機器人 %1，攝影機 %2）：%3</translation>
    </message>
</context>
<context>
    <name>retrace::ui::CoverageMapView</name>
    <message>
        <source>Where the board's corners have been captured: cover the whole image, edges and corners included.</source>
        <translation>已擷取棋盤角點的位置：請覆蓋整個影像，包括邊緣與角落。</translation>
    </message>
    <message numerus="yes">
        <source>%1% covered, %n view(s)</source>
        <translation>
            <numerusform>已覆蓋 %1%，%n 個視角</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>retrace::ui::DeleteWaypointCommand</name>
    <message>
        <source>Delete waypoint %1</source>
        <translation>刪除航點 %1</translation>
    </message>
</context>
<context>
    <name>retrace::ui::EditWaypointCommand</name>
    <message>
        <source>Make waypoint %1 %2</source>
        <translation>將航點 %1 設為 %2</translation>
    </message>
    <message>
        <source>Edit the notes of waypoint %1</source>
        <translation>編輯航點 %1 的備註</translation>
    </message>
</context>
<context>
    <name>retrace::ui::Gamepad</name>
    <message>
        <source>No gamepad (SDL: %1)</source>
        <translation>沒有遊戲手把（SDL：%1）</translation>
    </message>
    <message>
        <source>No gamepad</source>
        <translation>沒有遊戲手把</translation>
    </message>
    <message>
        <source>Gamepad: %1</source>
        <translation>遊戲手把：%1</translation>
    </message>
    <message>
        <source>unnamed gamepad</source>
        <translation>未命名的遊戲手把</translation>
    </message>
</context>
<context>
    <name>retrace::ui::GamepadSettingsDialog</name>
    <message>
        <source>Gamepad</source>
        <translation>遊戲手把</translation>
    </message>
    <message>
        <source>Deflections below this fraction of the full range count as centred (stop).</source>
        <translation>低於全行程此比例的偏移視為回中（停止）。</translation>
    </message>
    <message>
        <source>Invert</source>
        <translation>反向</translation>
    </message>
    <message>
        <source>Deadzone:</source>
        <translation>死區：</translation>
    </message>
    <message>
        <source>Forward speed:</source>
        <translation>前進速度：</translation>
    </message>
    <message>
        <source>Turn:</source>
        <translation>轉向：</translation>
    </message>
    <message>
        <source>No gamepad</source>
        <translation>沒有遊戲手把</translation>
    </message>
    <message>
        <source>%1: forward %2, turn %3 (with the saved mapping)</source>
        <translation>%1：前進 %2，轉向 %3（依已儲存的對應）</translation>
    </message>
</context>
<context>
    <name>retrace::ui::InsertWaypointCommand</name>
    <message>
        <source>Insert waypoint %1</source>
        <translation>插入航點 %1</translation>
    </message>
</context>
<context>
    <name>retrace::ui::JoystickPad</name>
    <message>
        <source>Drag to drive; let go to stop.</source>
        <translation>拖曳以行駛；放開即停止。</translation>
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
        <translation>教導</translation>
    </message>
    <message>
        <source>Route</source>
        <translation>路線</translation>
    </message>
    <message>
        <source>Replay</source>
        <translation>重播</translation>
    </message>
    <message>
        <source>Release stop</source>
        <translation>解除停止</translation>
    </message>
    <message>
        <source>EMERGENCY STOP (Space / Esc)</source>
        <translation>緊急停止（空白鍵 / Esc）</translation>
    </message>
    <message>
        <source>The demo route could not be taught: %1</source>
        <translation>無法教導示範路線：%1</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>檔案(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Connect…</source>
        <translation>連線(&amp;C)…</translation>
    </message>
    <message>
        <source>Ctrl+K</source>
        <translation>Ctrl+K</translation>
    </message>
    <message>
        <source>&amp;Open route…</source>
        <translation>開啟路線(&amp;O)…</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>儲存(&amp;S)</translation>
    </message>
    <message>
        <source>Save &amp;as…</source>
        <translation>另存新檔(&amp;A)…</translation>
    </message>
    <message>
        <source>&amp;Recent routes</source>
        <translation>最近的路線(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>結束(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>編輯(&amp;E)</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>復原(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>重做(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>檢視(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Teach</source>
        <translation>教導(&amp;T)</translation>
    </message>
    <message>
        <source>Ctrl+1</source>
        <translation>Ctrl+1</translation>
    </message>
    <message>
        <source>&amp;Route</source>
        <translation>路線(&amp;R)</translation>
    </message>
    <message>
        <source>Ctrl+2</source>
        <translation>Ctrl+2</translation>
    </message>
    <message>
        <source>Re&amp;play</source>
        <translation>重播(&amp;P)</translation>
    </message>
    <message>
        <source>Ctrl+3</source>
        <translation>Ctrl+3</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>語言(&amp;L)</translation>
    </message>
    <message>
        <source>System default</source>
        <translation>系統預設</translation>
    </message>
    <message>
        <source>The language changes when Retrace starts again.</source>
        <translation>語言將在 Retrace 下次啟動時變更。</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>說明(&amp;H)</translation>
    </message>
    <message>
        <source>&amp;About Retrace</source>
        <translation>關於 Retrace(&amp;A)</translation>
    </message>
    <message>
        <source>About Retrace</source>
        <translation>關於 Retrace</translation>
    </message>
    <message>
        <source>&lt;b&gt;Retrace %1&lt;/b&gt;&lt;p&gt;Visual teach-and-replay navigation for mobile robots by multi-waypoint visual homing.&lt;/p&gt;</source>
        <translation>&lt;b&gt;Retrace %1&lt;/b&gt;&lt;p&gt;以多航點視覺歸航實現的行動機器人視覺教導與重播導航。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Teaching the demo route of %1 with the scripted operator (once; it is kept for the next start)…</source>
        <translation>正在以腳本操作員教導 %1 的示範路線（僅此一次；會保留供下次啟動使用）…</translation>
    </message>
    <message>
        <source>Cannot open the route: %1</source>
        <translation>無法開啟路線：%1</translation>
    </message>
    <message>
        <source>Stop released: the robot may move again (Resume continues a replay).</source>
        <translation>已解除停止：機器人可以再次移動（按「繼續」可接續重播）。</translation>
    </message>
    <message>
        <source>Save the taught route</source>
        <translation>儲存已教導的路線</translation>
    </message>
    <message>
        <source>Routes (*.retrace)</source>
        <translation>路線 (*.retrace)</translation>
    </message>
    <message>
        <source>Recover the route?</source>
        <translation>要復原路線嗎？</translation>
    </message>
    <message>
        <source>Teaching a route was interrupted. Recover the waypoints taught so far?</source>
        <translation>路線的教導被中斷了。要復原目前為止已教導的航點嗎？</translation>
    </message>
    <message>
        <source>Save the recovered route</source>
        <translation>儲存復原的路線</translation>
    </message>
    <message>
        <source>Not recovered</source>
        <translation>未復原</translation>
    </message>
    <message>
        <source>Cannot connect</source>
        <translation>無法連線</translation>
    </message>
    <message>
        <source>No such world: %1</source>
        <translation>沒有此世界：%1</translation>
    </message>
    <message>
        <source>Connected to %1</source>
        <translation>已連線到 %1</translation>
    </message>
    <message>
        <source>Open a route folder (NAME.retrace)</source>
        <translation>開啟路線資料夾（NAME.retrace）</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>已儲存 %1</translation>
    </message>
    <message>
        <source>Save the route as</source>
        <translation>路線另存為</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>工具(&amp;T)</translation>
    </message>
    <message>
        <source>&amp;Calibrate camera…</source>
        <translation>校正相機(&amp;C)…</translation>
    </message>
    <message>
        <source>Camera calibrated: %1</source>
        <translation>相機已校正：%1</translation>
    </message>
    <message>
        <source>Open past &amp;replay…</source>
        <translation>開啟過去的重播(&amp;R)…</translation>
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
        <translation>開啟中的路線有未儲存的變更</translation>
    </message>
    <message>
        <source>Not saved</source>
        <translation>未儲存</translation>
    </message>
    <message>
        <source>The taught route was not saved: %1</source>
        <translation>教導的路線未儲存：%1</translation>
    </message>
    <message>
        <source>Replay ended.</source>
        <translation>重播已結束。</translation>
    </message>
    <message>
        <source>Teaching the demo route: %1 of %2 waypoints driven</source>
        <translation>正在教導示範路線：已行駛 %1／%2 個航點</translation>
    </message>
    <message>
        <source>Emergency stop: the robot is stopped. Press Release stop before it may move again.</source>
        <translation>緊急停止：機器人已停止。在它可以再次移動前，請按「解除停止」。</translation>
    </message>
    <message>
        <source>Refused</source>
        <translation>已拒絕</translation>
    </message>
    <message>
        <source>EMERGENCY STOP (Esc; Space types while the robot is still)</source>
        <translation>緊急停止（Esc；機器人靜止時空白鍵用於輸入）</translation>
    </message>
    <message>
        <source>A replay is commanding the robot: stop it in the Replay mode to drive or teach.</source>
        <translation>重播正在控制機器人：請在重播模式中停止它，才能駕駛或教導。</translation>
    </message>
    <message>
        <source>Start teaching</source>
        <translation>開始教導</translation>
    </message>
    <message>
        <source>Cannot teach</source>
        <translation>無法教導</translation>
    </message>
    <message>
        <source>No robot is connected for teaching (robot %1, camera %2).</source>
        <translation>沒有連線可供教導的機器人（機器人 %1，攝影機 %2）。</translation>
    </message>
    <message>
        <source>Cannot open the route</source>
        <translation>無法開啟路線</translation>
    </message>
    <message>
        <source>The route %1 cannot be opened:
%2</source>
        <translation>無法開啟路線 %1：
%2</translation>
    </message>
    <message>
        <source>The interrupted route was not saved to %1: %2</source>
        <translation>中斷的路線未儲存至 %1：%2</translation>
    </message>
    <message>
        <source>The route %1 was not saved: %2
The copy on disk is unchanged.</source>
        <translation>路線 %1 未儲存：%2
磁碟上的副本未變更。</translation>
    </message>
    <message>
        <source>The route was not saved as %1: %2</source>
        <translation>路線未另存為 %1：%2</translation>
    </message>
    <message numerus="yes">
        <source>Route saved: %n waypoint(s) in %1</source>
        <translation>
            <numerusform>路線已儲存：%n 個航點，存於 %1</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>retrace::ui::MoveWaypointCommand</name>
    <message>
        <source>Move waypoint %1 to %2</source>
        <translation>將航點 %1 移到 %2</translation>
    </message>
</context>
<context>
    <name>retrace::ui::PastReplayDialog</name>
    <message>
        <source>%1: cannot read it: %2</source>
        <translation>%1：無法讀取：%2</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>Replay of %1 (%2), %3</source>
        <translation>%1 的重播（%2），%3</translation>
    </message>
    <message>
        <source>Open a past replay (the folder with report.json and telemetry.csv)</source>
        <translation>開啟過去的重播（含 report.json 與 telemetry.csv 的資料夾）</translation>
    </message>
    <message>
        <source>Cannot open the replay</source>
        <translation>無法開啟重播</translation>
    </message>
    <message>
        <source>%1: not valid JSON at line %2, column %3: %4</source>
        <translation>%1：第 %2 行第 %3 欄處不是有效的 JSON：%4</translation>
    </message>
</context>
<context>
    <name>retrace::ui::RenameRouteCommand</name>
    <message>
        <source>Rename the route to %1</source>
        <translation>將路線重新命名為 %1</translation>
    </message>
</context>
<context>
    <name>retrace::ui::ReplayModeWidget</name>
    <message>
        <source>No route</source>
        <translation>沒有路線</translation>
    </message>
    <message>
        <source>Open route…</source>
        <translation>開啟路線…</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>開始</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>暫停</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>停止</translation>
    </message>
    <message>
        <source>Route:</source>
        <translation>路線：</translation>
    </message>
    <message>
        <source>Method:</source>
        <translation>方法：</translation>
    </message>
    <message>
        <source>Max speed:</source>
        <translation>最高速度：</translation>
    </message>
    <message>
        <source>Ready</source>
        <translation>就緒</translation>
    </message>
    <message>
        <source>%v of %m waypoints</source>
        <translation>%v / %m 個航點</translation>
    </message>
    <message>
        <source>The camera view beside the target reference appears here.</source>
        <translation>相機畫面與目標參考影像會並排顯示於此。</translation>
    </message>
    <message>
        <source>Cannot replay: %1</source>
        <translation>無法重播：%1</translation>
    </message>
    <message>
        <source>Ready to replay</source>
        <translation>可以重播</translation>
    </message>
    <message>
        <source>Starting…</source>
        <translation>正在開始…</translation>
    </message>
    <message>
        <source>Arrived at waypoint %1 of %2</source>
        <translation>已抵達航點 %1 / %2</translation>
    </message>
    <message>
        <source>Searching for waypoint %1 of %2</source>
        <translation>正在搜尋航點 %1 / %2</translation>
    </message>
    <message>
        <source>Approaching waypoint %1 of %2</source>
        <translation>正在接近航點 %1 / %2</translation>
    </message>
    <message>
        <source>Aligning heading at waypoint %1 of %2</source>
        <translation>正在航點 %1 / %2 對齊航向</translation>
    </message>
    <message>
        <source>Arrived: route finished</source>
        <translation>已抵達：路線完成</translation>
    </message>
    <message>
        <source>Lost at waypoint %1</source>
        <translation>在航點 %1 迷失</translation>
    </message>
    <message>
        <source>Stopped</source>
        <translation>已停止</translation>
    </message>
    <message>
        <source>Paused: the robot is stopped</source>
        <translation>已暫停：機器人已停止</translation>
    </message>
    <message>
        <source>Emergency stop: the robot is stopped (Resume continues)</source>
        <translation>緊急停止：機器人已停止（按「繼續」可接續）</translation>
    </message>
    <message>
        <source>Route finished</source>
        <translation>路線完成</translation>
    </message>
    <message>
        <source>Lost (%1)</source>
        <translation>迷失（%1）</translation>
    </message>
    <message>
        <source>Saved in %1</source>
        <translation>已儲存於 %1</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>繼續</translation>
    </message>
    <message>
        <source>Paused: %1</source>
        <translation>已暫停：%1</translation>
    </message>
    <message>
        <source>&lt;b&gt;Paused:&lt;/b&gt; %1. The robot is stopped. Resume goes on towards the same waypoint once the robot answers again.</source>
        <translation>&lt;b&gt;已暫停：&lt;/b&gt;%1。機器人已停止。機器人再次回應後，繼續會朝同一個航點前進。</translation>
    </message>
    <message>
        <source>Cannot start</source>
        <translation>無法開始</translation>
    </message>
    <message>
        <source>Lost at milestone %1</source>
        <translation>在里程碑 %1 迷失</translation>
    </message>
    <message>
        <source>Following the funnel lane to milestone %1 of %2</source>
        <translation>沿漏斗通道前往第 %1 個里程碑（共 %2 個）</translation>
    </message>
    <message>
        <source>Cannot replay</source>
        <translation>無法重播</translation>
    </message>
    <message>
        <source>Cannot replay %1: %2</source>
        <translation>無法重播 %1：%2</translation>
    </message>
    <message>
        <source>taught %v of %m</source>
        <translation>已教導 %v／%m</translation>
    </message>
    <message>
        <source>Stopped by the operator</source>
        <translation>已由操作員停止</translation>
    </message>
    <message numerus="yes">
        <source>%1 (%n waypoint(s))</source>
        <translation>
            <numerusform>%1（%n 個航點）</numerusform>
        </translation>
    </message>
    <message>
        <source>Driving to waypoint %1 of %2 on the taught odometry (too few features in view)</source>
        <translation>依示教的里程計駛向航點 %1／%2（視野中特徵太少）</translation>
    </message>
    <message>
        <source>Going back to where waypoint %1 was last seen</source>
        <translation>返回最後看到航點 %1 的位置</translation>
    </message>
</context>
<context>
    <name>retrace::ui::ReplayWorker</name>
    <message>
        <source>the application quit during the replay</source>
        <translation>應用程式在重播期間結束</translation>
    </message>
</context>
<context>
    <name>retrace::ui::RetakeSource</name>
    <message>
        <source>No camera frame from the robot yet: connect it in the Teach mode first.</source>
        <translation>尚未收到機器人的相機影像：請先在教導模式連線。</translation>
    </message>
    <message>
        <source>The robot's camera failed: %1</source>
        <translation>機器人的相機故障：%1</translation>
    </message>
    <message>
        <source>No robot pose yet: connect the robot in the Teach mode first.</source>
        <translation>尚無機器人位姿：請先在教導模式連接機器人。</translation>
    </message>
    <message>
        <source>The robot's camera gives %1x%2 images, but the route was taught at %3x%4.</source>
        <translation>機器人的相機提供 %1x%2 影像，但路線是以 %3x%4 教導的。</translation>
    </message>
</context>
<context>
    <name>retrace::ui::RouteDocument</name>
    <message>
        <source>there is no waypoint %1</source>
        <translation>沒有航點 %1</translation>
    </message>
    <message>
        <source>%1 is not possible: %2</source>
        <translation>無法%1：%2</translation>
    </message>
    <message>
        <source>no route is open</source>
        <translation>沒有開啟的路線</translation>
    </message>
    <message>
        <source>waypoint %1</source>
        <translation>航點 %1</translation>
    </message>
</context>
<context>
    <name>retrace::ui::RouteModeWidget</name>
    <message>
        <source>No route open. Teach one, or open one with File &gt; Open.</source>
        <translation>尚未開啟路線。請教導一條，或以「檔案 &gt; 開啟」開啟。</translation>
    </message>
    <message>
        <source>Select a waypoint to see its image and features.</source>
        <translation>選取一個航點以查看其影像與特徵。</translation>
    </message>
    <message>
        <source>Waypoint %1 (%2), taught at %3 s; odometry x %4 m, z %5 m, heading %6°.</source>
        <translation>航點 %1（%2），於 %3 s 教導；里程計 x %4 m，z %5 m，航向 %6°。</translation>
    </message>
    <message>
        <source>Route name</source>
        <translation>路線名稱</translation>
    </message>
    <message>
        <source>Route:</source>
        <translation>路線：</translation>
    </message>
    <message>
        <source>Insert (retake here)</source>
        <translation>插入（在此重拍）</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>刪除</translation>
    </message>
    <message>
        <source>Move up</source>
        <translation>上移</translation>
    </message>
    <message>
        <source>Ctrl+Up</source>
        <translation>Ctrl+Up</translation>
    </message>
    <message>
        <source>Move down</source>
        <translation>下移</translation>
    </message>
    <message>
        <source>Ctrl+Down</source>
        <translation>Ctrl+Down</translation>
    </message>
    <message>
        <source>Make %1</source>
        <translation>設為%1</translation>
    </message>
    <message>
        <source>Notes about this waypoint (Enter to keep)</source>
        <translation>此航點的備註（按 Enter 保留）</translation>
    </message>
    <message>
        <source>Kind:</source>
        <translation>類型：</translation>
    </message>
    <message>
        <source>Notes:</source>
        <translation>備註：</translation>
    </message>
    <message>
        <source>Checks before a replay:</source>
        <translation>重播前檢查：</translation>
    </message>
    <message>
        <source>True pose x %1 m, z %2 m.</source>
        <translation>真實位姿 x %1 m，z %2 m。</translation>
    </message>
    <message>
        <source>Insert the robot's current view after the selected waypoint</source>
        <translation>在所選航點之後插入機器人目前的視野</translation>
    </message>
    <message>
        <source>No route is open.</source>
        <translation>沒有開啟的路線。</translation>
    </message>
    <message>
        <source>No robot to retake the image with.</source>
        <translation>沒有可用來重拍影像的機器人。</translation>
    </message>
    <message>
        <source>Checking the route…</source>
        <translation>正在檢查路線…</translation>
    </message>
    <message>
        <source>No problems found.</source>
        <translation>未發現問題。</translation>
    </message>
    <message numerus="yes">
        <source>%n waypoint(s) (%1 stop), %2 m taught</source>
        <translation>
            <numerusform>%n 個航點（%1 個停止點），教導 %2 m</numerusform>
        </translation>
    </message>
    <message>
        <source>camera %1×%2 px, mount %3</source>
        <translation>相機 %1×%2 px，安裝 %3</translation>
    </message>
</context>
<context>
    <name>retrace::ui::SafetySupervisor</name>
    <message>
        <source>%1 is refused: the emergency stop is latched. Press Release stop first, once the robot's way is clear.</source>
        <translation>已拒絕%1：緊急停止已鎖定。待機器人的路徑淨空後，請先按「解除停止」。</translation>
    </message>
    <message>
        <source>%1 is refused: a replay is commanding the robot. Stop it in the Replay mode first.</source>
        <translation>已拒絕%1：重播正在控制機器人。請先在重播模式中停止它。</translation>
    </message>
    <message>
        <source>%1 is refused: a route is being taught. Finish or discard it in the Teach mode first.</source>
        <translation>已拒絕%1：正在教導路線。請先在教導模式中完成或捨棄它。</translation>
    </message>
</context>
<context>
    <name>retrace::ui::ScreenshotTour</name>
    <message>
        <source>cannot create the folder %1</source>
        <translation>無法建立資料夾 %1</translation>
    </message>
    <message>
        <source>a route to replay</source>
        <translation>可重播的路線</translation>
    </message>
    <message>
        <source>gave up waiting for %1</source>
        <translation>等待 %1 逾時，已放棄</translation>
    </message>
    <message>
        <source>the live camera</source>
        <translation>即時相機畫面</translation>
    </message>
    <message>
        <source>a captured reference</source>
        <translation>已擷取的參考影像</translation>
    </message>
    <message>
        <source>cannot save teach.png</source>
        <translation>無法儲存 teach.png</translation>
    </message>
    <message>
        <source>the end of teaching</source>
        <translation>教導結束</translation>
    </message>
    <message>
        <source>cannot save route.png</source>
        <translation>無法儲存 route.png</translation>
    </message>
    <message>
        <source>replay telemetry</source>
        <translation>重播遙測</translation>
    </message>
    <message>
        <source>wrote %1</source>
        <translation>已寫出 %1</translation>
    </message>
    <message>
        <source>cannot save the replay screenshots</source>
        <translation>無法儲存重播的螢幕截圖</translation>
    </message>
</context>
<context>
    <name>retrace::ui::SimMapView</name>
    <message>
        <source>green: ground truth and trail · grey: odometry · blue: taught route</source>
        <translation>綠色：真值與軌跡 · 灰色：里程計 · 藍色：已教導的路線</translation>
    </message>
    <message>
        <source>Waypoint %1 of %2</source>
        <translation>航點 %1／%2</translation>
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
        <translation>已拒絕 %1 m/s：%2 為 %3 至 %4 m/s。</translation>
    </message>
    <message>
        <source>%1's fixed speed</source>
        <translation>%1 的固定速度</translation>
    </message>
    <message>
        <source>%1's maximal speed</source>
        <translation>%1 的最高速度</translation>
    </message>
    <message>
        <source>The speed %1 drives at, %2 to %3 m/s</source>
        <translation>%1 行駛的速度，%2 至 %3 m/s</translation>
    </message>
    <message>
        <source>The most %1 may drive at, %2 to %3 m/s</source>
        <translation>%1 可行駛的最高速度，%2 至 %3 m/s</translation>
    </message>
</context>
<context>
    <name>retrace::ui::StatusPanel</name>
    <message>
        <source>Robot: not connected</source>
        <translation>機器人：未連線</translation>
    </message>
    <message>
        <source>Homing loop: –</source>
        <translation>歸航迴圈：–</translation>
    </message>
    <message>
        <source>Robot: %1 connected</source>
        <translation>機器人：%1 已連線</translation>
    </message>
    <message>
        <source>, battery %1 %</source>
        <translation>，電量 %1%</translation>
    </message>
    <message>
        <source>, EMERGENCY STOP</source>
        <translation>，緊急停止</translation>
    </message>
    <message>
        <source>Homing loop: %1 Hz</source>
        <translation>歸航迴圈：%1 Hz</translation>
    </message>
    <message>
        <source>Sim %1 s · %2</source>
        <translation>模擬 %1 s · %2</translation>
    </message>
    <message>
        <source>Connected %1 s · %2</source>
        <translation>已連線 %1 s · %2</translation>
    </message>
    <message>
        <source>Camera: not connected</source>
        <translation>攝影機：未連線</translation>
    </message>
    <message>
        <source>Robot: %1, link lost</source>
        <translation>機器人：%1，連線中斷</translation>
    </message>
    <message>
        <source>Robot: %1, waiting for the link</source>
        <translation>機器人：%1，等待連線</translation>
    </message>
    <message>
        <source>Camera: %1, no frames since connecting (%2 s)</source>
        <translation>攝影機：%1，連線後沒有影格（%2 秒）</translation>
    </message>
    <message>
        <source>Camera: %1, no frames for %2 s</source>
        <translation>攝影機：%1，%2 秒沒有影格</translation>
    </message>
    <message>
        <source>Camera: %1</source>
        <translation>攝影機：%1</translation>
    </message>
    <message>
        <source>, %1×%2</source>
        <translation>，%1×%2</translation>
    </message>
    <message>
        <source> at %1 fps</source>
        <translation>，%1 fps</translation>
    </message>
    <message>
        <source>Camera: %1, %2×%3</source>
        <translation>攝影機：%1，%2×%3</translation>
    </message>
    <message>
        <source>Robot: not connected: %1</source>
        <translation>機器人：未連線：%1</translation>
    </message>
</context>
<context>
    <name>retrace::ui::TeachModeWidget</name>
    <message>
        <source>Connecting to the camera…</source>
        <translation>正在連線到相機…</translation>
    </message>
    <message>
        <source>The current reference appears when teaching starts.</source>
        <translation>開始教導時會顯示目前的參考影像。</translation>
    </message>
    <message>
        <source>Matches with the reference: –</source>
        <translation>與參考影像的匹配數：–</translation>
    </message>
    <message>
        <source>Drive to the start of the route, then press Start teaching.</source>
        <translation>行駛到路線起點，然後按「開始教導」。</translation>
    </message>
    <message>
        <source>Speed limit: %1 m/s</source>
        <translation>速度上限：%1 m/s</translation>
    </message>
    <message>
        <source>Turn limit: %1 deg/s</source>
        <translation>轉向上限：%1 度/s</translation>
    </message>
    <message>
        <source>Start teaching</source>
        <translation>開始教導</translation>
    </message>
    <message>
        <source>Mark waypoint</source>
        <translation>標記航點</translation>
    </message>
    <message>
        <source>The robot stops here; its view becomes a stop waypoint (turn after it).</source>
        <translation>機器人會在此停下；其視角成為停靠航點（之後轉向）。</translation>
    </message>
    <message>
        <source>Finish</source>
        <translation>完成</translation>
    </message>
    <message>
        <source>Discard</source>
        <translation>捨棄</translation>
    </message>
    <message>
        <source>Live camera</source>
        <translation>即時相機</translation>
    </message>
    <message>
        <source>Current reference</source>
        <translation>目前參考影像</translation>
    </message>
    <message>
        <source>Captured references</source>
        <translation>已擷取的參考影像</translation>
    </message>
    <message>
        <source>Matches with the reference: %1</source>
        <translation>與參考影像的匹配數：%1</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>Waypoint %1 captured (%2).</source>
        <translation>已擷取航點 %1（%2）。</translation>
    </message>
    <message>
        <source>Teaching: drive the route; Mark waypoint where the robot must stop and turn; Finish at its end.</source>
        <translation>教導中：沿路線行駛；在機器人必須停下並轉向處按「標記航點」；在終點按「完成」。</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>未儲存：%1</translation>
    </message>
    <message>
        <source>No camera: %1</source>
        <translation>沒有相機：%1</translation>
    </message>
    <message>
        <source>Gamepad…</source>
        <translation>遊戲手把…</translation>
    </message>
    <message>
        <source>Deadzone and axis mapping of the gamepad</source>
        <translation>遊戲手把的死區與軸向對應</translation>
    </message>
    <message>
        <source>Drive (joystick, gamepad, arrows or WASD, Shift: fast)</source>
        <translation>駕駛（搖桿、遊戲手把、方向鍵或 WASD，Shift：快速）</translation>
    </message>
    <message>
        <source>Discard the route?</source>
        <translation>捨棄路線？</translation>
    </message>
    <message numerus="yes">
        <source>Discard the route being taught? Its %n waypoint(s) will be lost.</source>
        <translation>
            <numerusform>要捨棄正在教導的路線嗎？它的 %n 個航點將會遺失。</numerusform>
        </translation>
    </message>
    <message>
        <source>The route was discarded. Press Start teaching to begin again.</source>
        <translation>路線已捨棄。請按「開始教導」重新開始。</translation>
    </message>
    <message>
        <source>Driving</source>
        <translation>駕駛</translation>
    </message>
    <message numerus="yes">
        <source>Saved %n waypoint(s) to %1.</source>
        <translation>
            <numerusform>已將 %n 個航點儲存到 %1。</numerusform>
        </translation>
    </message>
    <message>
        <source>Warning: %1</source>
        <translation>警告：%1</translation>
    </message>
</context>
<context>
    <name>retrace::ui::TeachWorker</name>
    <message>
        <source>nothing taught yet: drive the robot first</source>
        <translation>尚未教導任何內容：請先行駛機器人</translation>
    </message>
</context>
<context>
    <name>retrace::ui::TelemetryPlots</name>
    <message>
        <source>Matches and inliers</source>
        <translation>匹配數與內點數</translation>
    </message>
    <message>
        <source>count</source>
        <translation>數量</translation>
    </message>
    <message>
        <source>Mean |Δv|</source>
        <translation>平均 |Δv|</translation>
    </message>
    <message>
        <source>px</source>
        <translation>px</translation>
    </message>
    <message>
        <source>φ, speed and turn rate</source>
        <translation>φ、速度與轉向速率</translation>
    </message>
    <message>
        <source>matches</source>
        <translation>匹配數</translation>
    </message>
    <message>
        <source>inliers</source>
        <translation>內點數</translation>
    </message>
    <message>
        <source>mean |Δv|</source>
        <translation>平均 |Δv|</translation>
    </message>
    <message>
        <source>arrival threshold</source>
        <translation>抵達門檻</translation>
    </message>
    <message>
        <source>arrival</source>
        <translation>抵達</translation>
    </message>
    <message>
        <source>φ (deg)</source>
        <translation>φ（度）</translation>
    </message>
    <message>
        <source>speed (cm/s)</source>
        <translation>速度（cm/s）</translation>
    </message>
    <message>
        <source>turn rate (deg/s)</source>
        <translation>轉向速率（度/s）</translation>
    </message>
    <message>
        <source>t (s)</source>
        <translation>t（s）</translation>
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
        <translation>中間點</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>停止點</translation>
    </message>
    <message>
        <source>Final</source>
        <translation>終點</translation>
    </message>
    <message>
        <source>%1  %2
x %3 m, z %4 m, %5°</source>
        <translation>%1  %2
x %3 m，z %4 m，%5°</translation>
    </message>
</context>
</TS>
