<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ja">
<context>
    <name>AboutDialog</name>
    <message>
        <source>In-hand rolling manipulation of a ball on a cloth: model, planning, the bench hand, recording and replay.</source>
        <translation>布の上のボールの手内転がし操作：モデル、計画、実験台のハンド、記録と再生。</translation>
    </message>
    <message>
        <source>Known limits of the model</source>
        <translation>モデルの既知の限界</translation>
    </message>
    <message>
        <source>The model is quasi-static: it ignores the cloth&apos;s bending viscosity and micro-slip at the contact. A real ball therefore spins markedly slower than the model predicts, while the orbit radius comes out only slightly smaller.</source>
        <translation>このモデルは準静的で、布の曲げ粘性と接触点での微小すべりを無視しています。そのため実際のボールはモデルの予測よりかなり遅く回転し、軌道半径はわずかに小さくなるだけです。</translation>
    </message>
    <message>
        <source>The linear map Xc = k B u is a good approximation only for |Xc| up to about 10 mm. Compare measured against model in the live plots: that comparison is their point.</source>
        <translation>線形写像 Xc = k B u がよい近似となるのは |Xc| が約 10 mm までです。ライブプロットで計測値とモデルを比較してください。その比較こそがプロットの目的です。</translation>
    </message>
    <message>
        <source>About ballcloth</source>
        <translation>ballcloth について</translation>
    </message>
</context>
<context>
    <name>ballcloth::widgets::ClothView</name>
    <message>
        <source>Left drag: orbit. Middle or Shift+left drag: pan. Wheel or right drag: zoom.</source>
        <translation>左ドラッグ：回転。中ドラッグまたは Shift+左ドラッグ：平行移動。ホイールまたは右ドラッグ：ズーム。</translation>
    </message>
    <message>
        <source>No equilibrium: %1</source>
        <translation>平衡なし：%1</translation>
    </message>
    <message>
        <source>Physics bench: the simulation&apos;s own cloth and ball (a model, not data)</source>
        <translation>物理ベンチ：シミュレーション自身の布とボール（モデルであり実測ではありません）</translation>
    </message>
</context>
<context>
    <name>ballcloth::widgets::ConnectionPanel</name>
    <message>
        <source>Simulated bench</source>
        <translation>シミュレーションの実験台</translation>
    </message>
    <message>
        <source>%1
serial number: %2</source>
        <translation>%1
シリアル番号：%2</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>不明</translation>
    </message>
    <message>
        <source>Simulated hand</source>
        <translation>シミュレーションハンド</translation>
    </message>
    <message>
        <source>Bench (serial)</source>
        <translation>実験台（シリアル）</translation>
    </message>
    <message>
        <source>Servo port</source>
        <translation>サーボポート</translation>
    </message>
    <message>
        <source>IMU port</source>
        <translation>IMU ポート</translation>
    </message>
    <message>
        <source>Servo baud</source>
        <translation>サーボ通信速度</translation>
    </message>
    <message>
        <source>IMU baud</source>
        <translation>IMU 通信速度</translation>
    </message>
    <message>
        <source>Auto-detect</source>
        <translation>自動検出</translation>
    </message>
    <message>
        <source>Refresh ports</source>
        <translation>ポートを再検索</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>接続</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>切断</translation>
    </message>
    <message>
        <source>Connected: %1</source>
        <translation>接続中：%1</translation>
    </message>
    <message>
        <source>Not connected</source>
        <translation>未接続</translation>
    </message>
</context>
<context>
    <name>ballcloth::gui::ControlDock</name>
    <message>
        <source>Control</source>
        <translation>操作</translation>
    </message>
    <message>
        <source>Manual</source>
        <translation>手動</translation>
    </message>
    <message>
        <source>Spin</source>
        <translation>回転</translation>
    </message>
    <message>
        <source>Orbit</source>
        <translation>軌道</translation>
    </message>
    <message>
        <source>Setup</source>
        <translation>設定</translation>
    </message>
    <message>
        <source>Connection, geometry, linear map and servo calibration</source>
        <translation>接続、形状、線形写像、サーボのキャリブレーション</translation>
    </message>
    <message>
        <source>Experiments</source>
        <translation>実験</translation>
    </message>
    <message>
        <source>Spin-rate sweep on the simulated bench, with its plots</source>
        <translation>シミュレーションの実験台での回転速度スイープとそのグラフ</translation>
    </message>
    <message>
        <source>Connection</source>
        <translation>接続</translation>
    </message>
</context>
<context>
    <name>ballcloth::gui::DemoDriver</name>
    <message>
        <source>could not write the screenshot %1</source>
        <translation>スクリーンショット %1 を書き込めませんでした</translation>
    </message>
</context>
<context>
    <name>ballcloth::widgets::DeviceText</name>
    <message>
        <source>serial hand: servos on %1, IMU on %2</source>
        <translation>シリアル接続のハンド：サーボ %1、IMU %2</translation>
    </message>
    <message>
        <source>replay of %1</source>
        <translation>%1 の再生</translation>
    </message>
    <message numerus="yes">
        <source>replay of %1 (%n samples)</source>
        <translation>
            <numerusform>%1 の再生（%n サンプル）</numerusform>
        </translation>
    </message>
    <message>
        <source>torque refused: clear the emergency stop first</source>
        <translation>トルクを拒否しました：先に非常停止を解除してください</translation>
    </message>
    <message>
        <source>emergency stop: torque off until the stop is cleared</source>
        <translation>非常停止：解除するまでトルクはオフです</translation>
    </message>
    <message>
        <source>emergency stop cleared: turn the torque on to continue</source>
        <translation>非常停止を解除しました：続けるにはトルクをオンにしてください</translation>
    </message>
    <message>
        <source>watchdog: no fingertip command for more than %1 ms, torque turned off</source>
        <translation>ウォッチドッグ：指先への指令が %1 ms 以上ないため、トルクをオフにしました</translation>
    </message>
    <message>
        <source>watchdog: IMU link silent for more than %1 ms, torque turned off</source>
        <translation>ウォッチドッグ：IMU からの受信が %1 ms 以上ないため、トルクをオフにしました</translation>
    </message>
    <message>
        <source>The run has already been started.</source>
        <translation>この実行はすでに開始されています。</translation>
    </message>
    <message>
        <source>Not a usable geometry: %1</source>
        <translation>使用できない形状です：%1</translation>
    </message>
    <message>
        <source>The run duration must be positive, got %1 s.</source>
        <translation>実行時間は正の値でなければなりません（指定値 %1 s）。</translation>
    </message>
    <message>
        <source>The linear fit failed: %1</source>
        <translation>線形フィットに失敗しました：%1</translation>
    </message>
    <message>
        <source>The linear fit failed.</source>
        <translation>線形フィットに失敗しました。</translation>
    </message>
    <message>
        <source>No plan: %1</source>
        <translation>計画なし：%1</translation>
    </message>
    <message>
        <source>The fingertips did not reach the start position (%1, %2) mm within %3 s.</source>
        <translation>指先が %3 s 以内に開始位置 (%1, %2) mm に到達しませんでした。</translation>
    </message>
    <message>
        <source>Recording failed: %1</source>
        <translation>記録に失敗しました：%1</translation>
    </message>
    <message>
        <source>The torque went off during the run.</source>
        <translation>実行中にトルクがオフになりました。</translation>
    </message>
    <message>
        <source>The torque went off during the run: %1</source>
        <translation>実行中にトルクがオフになりました：%1</translation>
    </message>
    <message>
        <source>No samples from the hand for %1 s.</source>
        <translation>ハンドから %1 s の間サンプルが届きませんでした。</translation>
    </message>
    <message>
        <source>target %1 °/s, repeat %2 (closed loop)</source>
        <translation>目標 %1 °/s の %2 回目（閉ループ）</translation>
    </message>
    <message>
        <source>target %1 °/s, repeat %2 (open loop)</source>
        <translation>目標 %1 °/s の %2 回目（開ループ）</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>%1: the run ended with status %2.</source>
        <translation>%1：実行が終了ステータス %2 で終わりました。</translation>
    </message>
    <message>
        <source>%1: the run&apos;s process could not be started.</source>
        <translation>%1：実行のプロセスを開始できませんでした。</translation>
    </message>
    <message>
        <source>%1: the run&apos;s summary could not be read.</source>
        <translation>%1：実行の概要を読み取れませんでした。</translation>
    </message>
    <message>
        <source>%1: the recorded session %2 could not be scored.</source>
        <translation>%1：記録したセッション %2 を評価できませんでした。</translation>
    </message>
    <message>
        <source>%1: the run failed.</source>
        <translation>%1：実行に失敗しました。</translation>
    </message>
    <message>
        <source>%1 does not exist: check that the device is plugged in and powered, and the port name; after a replug the port may have a new name.</source>
        <translation>%1 が存在しません。機器が接続され電源が入っていること、ポート名を確認してください。差し直すとポート名が変わることがあります。</translation>
    </message>
    <message>
        <source>Permission denied on %1: add your user to the dialout group (sudo usermod -aG dialout $USER, then log out and in again) or give the device a udev rule.</source>
        <translation>%1 へのアクセスが拒否されました。ユーザーを dialout グループに追加する（sudo usermod -aG dialout $USER の後、ログアウトして再ログイン）か、機器に udev ルールを設定してください。</translation>
    </message>
    <message>
        <source>%1 is busy: another program holds it open (another ballcloth, a serial monitor, ModemManager); close it. `fuser %1` shows which process.</source>
        <translation>%1 は使用中です。別のプログラム（別の ballcloth、シリアルモニタ、ModemManager）が開いています。閉じてください。どのプロセスかは `fuser %1` で分かります。</translation>
    </message>
    <message>
        <source>%1 is not a serial device: choose a serial port (/dev/ttyUSB*, /dev/ttyACM*, /dev/rfcomm*) or a pseudo-terminal.</source>
        <translation>%1 はシリアルデバイスではありません。シリアルポート（/dev/ttyUSB*、/dev/ttyACM*、/dev/rfcomm*）または擬似端末を選んでください。</translation>
    </message>
    <message>
        <source>%1 does not accept the baud rate or line settings.</source>
        <translation>%1 はこのボーレートまたは回線設定を受け付けません。</translation>
    </message>
    <message>
        <source>%1 is not open.</source>
        <translation>%1 は開いていません。</translation>
    </message>
    <message>
        <source>%1 went away (unplugged, powered off or the simulator stopped); reconnect it.</source>
        <translation>%1 が切断されました（抜けた、電源が切れた、またはシミュレータが停止した）。接続し直してください。</translation>
    </message>
    <message>
        <source>%1 cannot be used: the operating system reported an error.</source>
        <translation>%1 を使用できません。OS がエラーを報告しました。</translation>
    </message>
    <message>
        <source>Servo bus on %1</source>
        <translation>サーボバス（%1）</translation>
    </message>
    <message>
        <source>IMU on %1</source>
        <translation>IMU（%1）</translation>
    </message>
    <message>
        <source>The hand&apos;s settings are not usable: %1</source>
        <translation>ハンドの設定が使えません：%1</translation>
    </message>
    <message>
        <source>The serial hand needs both ports: the servo bus adapter and the IMU&apos;s serial or Bluetooth port.</source>
        <translation>シリアル接続のハンドには 2 つのポートが必要です：サーボバスのアダプタと、IMU のシリアルまたは Bluetooth のポート。</translation>
    </message>
    <message>
        <source>The servo and IMU ports are the same path (%1): choose two ports.</source>
        <translation>サーボと IMU のポートが同じパス（%1）です。別々のポートを選んでください。</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>Servo bus on %1: the fingertip servos do not answer; check the IDs, the baud rate and the bus power (Bench &gt; Servos… scans the bus).</source>
        <translation>サーボバス（%1）：指先のサーボが応答しません。ID、ボーレート、バスの電源を確認してください（ベンチ &gt; サーボ… でバスを走査できます）。</translation>
    </message>
    <message>
        <source>Servo bus on %1: the servos answered but refused their position limits or bus watchdog; check that no other program drives them.</source>
        <translation>サーボバス（%1）：サーボは応答しましたが、位置制限またはバスウォッチドッグの設定を受け付けませんでした。他のプログラムがサーボを動かしていないか確認してください。</translation>
    </message>
    <message>
        <source>IMU on %1: no WitMotion frames at any common baud rate; check that the IMU is powered and paired, and the port.</source>
        <translation>IMU（%1）：どの一般的なボーレートでも WitMotion のフレームが届きません。IMU の電源とペアリング、ポートを確認してください。</translation>
    </message>
    <message>
        <source>The simulated ball has no equilibrium on this geometry at the start heights: %1</source>
        <translation>この形状では、開始時の高さでシミュレーションのボールに平衡がありません：%1</translation>
    </message>
    <message>
        <source>%1 cannot be replayed: %2</source>
        <translation>%1 は再生できません：%2</translation>
    </message>
    <message>
        <source>the file is missing or not readable</source>
        <translation>ファイルが見つからないか、読み取れません</translation>
    </message>
    <message>
        <source>not valid JSON (the file is damaged or truncated)</source>
        <translation>JSON として正しくありません（ファイルが壊れているか途中で切れています）</translation>
    </message>
    <message>
        <source>the top level must be a JSON object</source>
        <translation>最上位は JSON オブジェクトでなければなりません</translation>
    </message>
    <message>
        <source>not a fingertip calibration (&quot;format&quot; must be &quot;ballcloth-fingertip-calibration&quot;)</source>
        <translation>指先のキャリブレーションではありません（&quot;format&quot; は &quot;ballcloth-fingertip-calibration&quot; でなければなりません）</translation>
    </message>
    <message>
        <source>unsupported calibration version (this program reads version 1)</source>
        <translation>対応していないキャリブレーションのバージョンです（このプログラムが読めるのはバージョン 1）</translation>
    </message>
    <message>
        <source>&quot;fingers&quot; must be an array of exactly 2 entries</source>
        <translation>&quot;fingers&quot; はちょうど 2 要素の配列でなければなりません</translation>
    </message>
    <message>
        <source>fingers[%1] is not an object</source>
        <translation>fingers[%1] がオブジェクトではありません</translation>
    </message>
    <message>
        <source>%1 is missing</source>
        <translation>%1 がありません</translation>
    </message>
    <message>
        <source>%1 must be an integer</source>
        <translation>%1 は整数でなければなりません</translation>
    </message>
    <message>
        <source>%1 must be a number</source>
        <translation>%1 は数値でなければなりません</translation>
    </message>
    <message>
        <source>a positive number</source>
        <translation>正の数</translation>
    </message>
    <message>
        <source>1 or -1</source>
        <translation>1 または -1</translation>
    </message>
    <message>
        <source>%1 must be %2, got %3</source>
        <translation>%1 は %2 でなければなりません（値：%3）</translation>
    </message>
    <message>
        <source>both fingers use servo id %1</source>
        <translation>両方の指がサーボ ID %1 を使っています</translation>
    </message>
    <message>
        <source>the file could not be written: %1</source>
        <translation>ファイルを書き込めませんでした：%1</translation>
    </message>
    <message>
        <source>simulated hand (a %1 mm, A %2 mm, R %3 mm; IMU %4 Hz, roll efficiency %5, spin efficiency %6)</source>
        <translation>シミュレーションのハンド（a %1 mm、A %2 mm、R %3 mm；IMU %4 Hz、転がり効率 %5、スピン効率 %6）</translation>
    </message>
    <message>
        <source>%1, got %2</source>
        <translation>%1（値：%2）</translation>
    </message>
    <message>
        <source>not a bench profile (&quot;format&quot; must be &quot;%1&quot;, or the file a fingertip calibration)</source>
        <translation>ベンチプロファイルではありません（&quot;format&quot; は &quot;%1&quot; であるか、ファイルが指先キャリブレーションである必要があります）</translation>
    </message>
    <message>
        <source>&quot;version&quot; must be a whole number from 1</source>
        <translation>&quot;version&quot; は 1 以上の整数でなければなりません</translation>
    </message>
    <message>
        <source>version %1 is newer than this program reads (up to %2): use a newer ballcloth</source>
        <translation>バージョン %1 はこのプログラムが読めるもの（%2 まで）より新しいです：新しい ballcloth を使ってください</translation>
    </message>
    <message>
        <source>%1 is not a field of a bench profile</source>
        <translation>%1 はベンチプロファイルの項目ではありません</translation>
    </message>
    <message>
        <source>%1 must be a JSON object</source>
        <translation>%1 は JSON オブジェクトでなければなりません</translation>
    </message>
    <message>
        <source>%1 must be a JSON object or null</source>
        <translation>%1 は JSON オブジェクトか null でなければなりません</translation>
    </message>
    <message>
        <source>%1 must be text</source>
        <translation>%1 は文字列でなければなりません</translation>
    </message>
    <message>
        <source>%1 must be a whole number %2</source>
        <translation>%1 は %2 の整数でなければなりません</translation>
    </message>
    <message>
        <source>%1 must be 3 numbers [x, y, z]</source>
        <translation>%1 は 3 つの数値 [x, y, z] でなければなりません</translation>
    </message>
    <message>
        <source>%1 must be within %2</source>
        <translation>%1 は %2 の範囲になければなりません</translation>
    </message>
    <message>
        <source>geometry: %1</source>
        <translation>形状：%1</translation>
    </message>
    <message>
        <source>unexpected content: %1</source>
        <translation>想定外の内容：%1</translation>
    </message>
    <message>
        <source>a fingertip calibration file: read as a bench profile with only the calibration (no ports, IMU bias or geometry); save the profile to keep the rest</source>
        <translation>指先キャリブレーションのファイルです：キャリブレーションだけのベンチプロファイルとして読みました（ポート、IMU のバイアス、形状はありません）。残りも保持するにはプロファイルを保存してください</translation>
    </message>
</context>
<context>
    <name>ballcloth::gui::HandController</name>
    <message>
        <source>Connect a hand first.</source>
        <translation>先にハンドを接続してください。</translation>
    </message>
    <message>
        <source>A replay cannot run a plan; connect a hand.</source>
        <translation>再生中は計画を実行できません。ハンドを接続してください。</translation>
    </message>
    <message>
        <source>A run is already going.</source>
        <translation>すでに実行中です。</translation>
    </message>
</context>
<context>
    <name>ballcloth::gui::LinkStatus</name>
    <message>
        <source>off</source>
        <translation>オフ</translation>
    </message>
    <message>
        <source>connecting</source>
        <translation>接続中</translation>
    </message>
    <message>
        <source>up</source>
        <translation>正常</translation>
    </message>
    <message>
        <source>LOST</source>
        <translation>切断</translation>
    </message>
    <message>
        <source>3-D %1 ms</source>
        <translation>3D %1 ms</translation>
    </message>
    <message>
        <source>No hand</source>
        <translation>ハンドなし</translation>
    </message>
    <message>
        <source>Servo %1 · IMU %2</source>
        <translation>サーボ %1 · IMU %2</translation>
    </message>
    <message>
        <source>%1 Hz · last %2 ms ago · %3 dropped</source>
        <translation>%1 Hz · 最終 %2 ms 前 · 欠落 %3</translation>
    </message>
    <message>
        <source>● REC</source>
        <translation>● 記録中</translation>
    </message>
    <message>
        <source>Recording to %1</source>
        <translation>%1 に記録中</translation>
    </message>
    <message>
        <source>Saved</source>
        <translation>保存済み</translation>
    </message>
    <message>
        <source>Last run recorded in %1</source>
        <translation>前回の実行は %1 に記録されました</translation>
    </message>
</context>
<context>
    <name>ballcloth::gui::MainMenus</name>
    <message>
        <source>&amp;Identify from session…</source>
        <translation>セッションから同定(&amp;I)…</translation>
    </message>
    <message>
        <source>Save identified &amp;model…</source>
        <translation>同定したモデルを保存(&amp;M)…</translation>
    </message>
    <message>
        <source>&amp;Use identified model</source>
        <translation>同定したモデルを使う(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>ファイル(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Hand</source>
        <translation>ハンド(&amp;H)</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>表示(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>ヘルプ(&amp;H)</translation>
    </message>
    <message>
        <source>&amp;Open session…</source>
        <translation>セッションを開く(&amp;O)…</translation>
    </message>
    <message>
        <source>&amp;Export plots as CSV…</source>
        <translation>プロットを CSV に書き出す(&amp;E)…</translation>
    </message>
    <message>
        <source>Save 3-D view as &amp;PNG…</source>
        <translation>3D ビューを PNG で保存(&amp;P)…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>終了(&amp;Q)</translation>
    </message>
    <message>
        <source>Connect &amp;simulated hand</source>
        <translation>シミュレーションハンドに接続(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Disconnect</source>
        <translation>切断(&amp;D)</translation>
    </message>
    <message>
        <source>&amp;Start</source>
        <translation>開始(&amp;S)</translation>
    </message>
    <message>
        <source>S&amp;top</source>
        <translation>停止(&amp;T)</translation>
    </message>
    <message>
        <source>&amp;Emergency stop</source>
        <translation>非常停止(&amp;E)</translation>
    </message>
    <message>
        <source>&amp;Reset 3-D view</source>
        <translation>3D ビューをリセット(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Pause plots</source>
        <translation>プロットを一時停止(&amp;P)</translation>
    </message>
    <message>
        <source>Replay: play / pause</source>
        <translation>記録の再生／一時停止</translation>
    </message>
    <message>
        <source>&amp;About ballcloth</source>
        <translation>ballcloth について(&amp;A)</translation>
    </message>
    <message>
        <source>3-D view from the &amp;front</source>
        <translation>3D ビュー：正面から(&amp;F)</translation>
    </message>
    <message>
        <source>3-D view from &amp;above</source>
        <translation>3D ビュー：真上から(&amp;A)</translation>
    </message>
    <message>
        <source>3-D view from the s&amp;ide</source>
        <translation>3D ビュー：側面から(&amp;I)</translation>
    </message>
    <message>
        <source>&amp;Bench</source>
        <translation>ベンチ(&amp;B)</translation>
    </message>
    <message>
        <source>Bench &amp;set-up…</source>
        <translation>ベンチのセットアップ(&amp;S)…</translation>
    </message>
    <message>
        <source>&amp;Ports…</source>
        <translation>ポート(&amp;P)…</translation>
    </message>
    <message>
        <source>S&amp;ervos…</source>
        <translation>サーボ(&amp;E)…</translation>
    </message>
    <message>
        <source>Fingertip &amp;zero and direction…</source>
        <translation>指先のゼロ点と向き(&amp;Z)…</translation>
    </message>
    <message>
        <source>&amp;IMU…</source>
        <translation>&amp;IMU…</translation>
    </message>
    <message>
        <source>Save bench &amp;profile…</source>
        <translation>ベンチプロファイルを保存(&amp;P)…</translation>
    </message>
    <message>
        <source>&amp;Open bench profile…</source>
        <translation>ベンチプロファイルを開く(&amp;O)…</translation>
    </message>
</context>
<context>
    <name>ballcloth::gui::MainWindow</name>
    <message>
        <source>The linear fit failed: %1</source>
        <translation>線形フィットに失敗しました：%1</translation>
    </message>
    <message>
        <source>Open session</source>
        <translation>セッションを開く</translation>
    </message>
    <message>
        <source>Export plots</source>
        <translation>プロットを書き出す</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>%1 に書き出しました</translation>
    </message>
    <message>
        <source>Save 3-D view</source>
        <translation>3D ビューを保存</translation>
    </message>
    <message>
        <source>PNG (*.png)</source>
        <translation>PNG (*.png)</translation>
    </message>
    <message>
        <source>Could not write %1</source>
        <translation>%1 に書き込めませんでした</translation>
    </message>
    <message>
        <source>Connecting…</source>
        <translation>接続しています…</translation>
    </message>
    <message>
        <source>Opening %1…</source>
        <translation>%1 を開いています…</translation>
    </message>
    <message>
        <source>Cannot start: %1</source>
        <translation>開始できません：%1</translation>
    </message>
    <message>
        <source>ballcloth — ball on cloth bench</source>
        <translation>ballcloth — 布上ボール実験台</translation>
    </message>
    <message>
        <source>Replay</source>
        <translation>再生</translation>
    </message>
    <message>
        <source>Open bench profile</source>
        <translation>ベンチプロファイルを開く</translation>
    </message>
    <message>
        <source>Bench profiles (*.json)</source>
        <translation>ベンチプロファイル (*.json)</translation>
    </message>
    <message>
        <source>Waiting for the Bench set-up to free the ports…</source>
        <translation>ベンチのセットアップがポートを解放するのを待っています…</translation>
    </message>
    <message>
        <source>Closing: ending the run and letting the hand go…</source>
        <translation>終了中：実行を終えてハンドを解放しています…</translation>
    </message>
</context>
<context>
    <name>ballcloth::widgets::ManualPanel</name>
    <message>
        <source>Contact point Xc = (%1, %2) mm, |Xc| = %3 mm</source>
        <translation>接触点 Xc = (%1, %2) mm、|Xc| = %3 mm</translation>
    </message>
    <message>
        <source>Ball centre height zG = %1 mm</source>
        <translation>ボール中心の高さ zG = %1 mm</translation>
    </message>
    <message numerus="yes">
        <source>Equilibrium found (%n iteration(s))</source>
        <translation>
            <numerusform>平衡が見つかりました（反復 %n 回）</numerusform>
        </translation>
    </message>
    <message>
        <source>Contact point Xc = —</source>
        <translation>接触点 Xc = —</translation>
    </message>
    <message>
        <source>Ball centre height zG = —</source>
        <translation>ボール中心の高さ zG = —</translation>
    </message>
    <message>
        <source>No equilibrium: %1</source>
        <translation>平衡なし：%1</translation>
    </message>
    <message>
        <source>z1 (front left)</source>
        <translation>z1（左前）</translation>
    </message>
    <message>
        <source>z2 (front right)</source>
        <translation>z2（右前）</translation>
    </message>
    <message>
        <source>Fingertip height. Arrow keys and the wheel move 0.1 mm, Page Up/Down 1 mm; double-click sets 0.</source>
        <translation>指先の高さ。矢印キーとホイールで 0.1 mm、Page Up/Down で 1 mm 動きます。ダブルクリックで 0 に戻ります。</translation>
    </message>
    <message>
        <source>Arrow keys / wheel: 0.1 mm steps. Double-click a control to zero it.</source>
        <translation>矢印キー／ホイール：0.1 mm 刻み。ダブルクリックで 0 に戻ります。</translation>
    </message>
</context>
<context>
    <name>ballcloth::widgets::ModelText</name>
    <message>
        <source>the session has %1 IMU samples, too few to identify anything (needs %2)</source>
        <translation>セッションの IMU サンプルは %1 個で、同定には少なすぎます（%2 個必要）</translation>
    </message>
    <message>
        <source>the session lasts %1 s, too short to identify anything (needs %2 s)</source>
        <translation>セッションの長さは %1 秒で、同定には短すぎます（%2 秒必要）</translation>
    </message>
    <message>
        <source>z1 barely moved (standard deviation %1 mm, needs %2 mm): cannot identify B&apos;s first column</source>
        <translation>z1 がほとんど動いていません（標準偏差 %1 mm、%2 mm 必要）：B の第 1 列を同定できません</translation>
    </message>
    <message>
        <source>z2 barely moved (standard deviation %1 mm, needs %2 mm): cannot identify B&apos;s second column</source>
        <translation>z2 がほとんど動いていません（標準偏差 %1 mm、%2 mm 必要）：B の第 2 列を同定できません</translation>
    </message>
    <message>
        <source>z1 and z2 moved together (correlation %1): cannot tell B&apos;s two columns apart</source>
        <translation>z1 と z2 が一緒に動いています（相関 %1）：B の 2 列を区別できません</translation>
    </message>
    <message>
        <source>the rolling built up too little spin about the vertical (spread %1°, needs %2°): cannot identify the spin efficiency</source>
        <translation>転がりによる鉛直軸まわりのスピンが小さすぎます（幅 %1°、%2° 必要）：スピン効率を同定できません</translation>
    </message>
    <message>
        <source>the commanded heights barely moved (standard deviation %1 mm): cannot identify the servo lag</source>
        <translation>指令高さがほとんど動いていません（標準偏差 %1 mm）：サーボの遅れを同定できません</translation>
    </message>
    <message>
        <source>sample %1 is not finite or not later than the one before: cannot identify from it</source>
        <translation>サンプル %1 が有限値でないか、前のサンプルより後の時刻ではありません：同定できません</translation>
    </message>
    <message>
        <source>cannot identify</source>
        <translation>同定できません</translation>
    </message>
    <message>
        <source>(%1, %2) mm</source>
        <translation>(%1, %2) mm</translation>
    </message>
    <message>
        <source>the geometry (a, A, R) is not usable</source>
        <translation>形状 (a, A, R) が使用できません</translation>
    </message>
    <message>
        <source>the input u = %1 is not finite</source>
        <translation>入力 u = %1 が有限値ではありません</translation>
    </message>
    <message>
        <source>anchors %1 and %2 are %3 mm apart, more than the 2A = %4 mm of cloth between them: the cloth cannot reach</source>
        <translation>固定点 %1 と %2 の間隔 %3 mm が、その間の布の長さ 2A = %4 mm を超えています：布が届きません</translation>
    </message>
    <message>
        <source>%1 (at the start, Xc = %2)</source>
        <translation>%1（開始時、Xc = %2）</translation>
    </message>
    <message>
        <source>no lower feasible point near Xc = %1</source>
        <translation>Xc = %1 の近くにより低い実行可能点がありません</translation>
    </message>
    <message>
        <source>no lower feasible point near Xc = %1: %2</source>
        <translation>Xc = %1 の近くにより低い実行可能点がありません：%2</translation>
    </message>
    <message>
        <source>no convergence in %1 Newton iterations (|dzG/dXc| = %2)</source>
        <translation>ニュートン法が %1 回の反復で収束しません（|dzG/dXc| = %2）</translation>
    </message>
    <message>
        <source>strand %1 would be slack (tension %2 N): no taut equilibrium</source>
        <translation>ストランド %1 がたるみます（張力 %2 N）：布が張った平衡がありません</translation>
    </message>
    <message>
        <source>strand %1 leaves the ball before its lowest point (gamma = %2 rad): anchor %1 is too low for the ball to rest on the cloth</source>
        <translation>ストランド %1 が最下点の手前でボールから離れます（gamma = %2 rad）：固定点 %1 が低すぎてボールが布に載りません</translation>
    </message>
    <message>
        <source>the stationary point at Xc = %1 is not a strict minimum (curvatures %2, %3 1/mm)</source>
        <translation>Xc = %1 の停留点は狭義の極小ではありません（曲率 %2, %3 1/mm）</translation>
    </message>
    <message>
        <source>the constraints hold only to %1 mm</source>
        <translation>拘束条件が %1 mm の精度でしか満たされません</translation>
    </message>
    <message>
        <source>unknown reason</source>
        <translation>不明な理由</translation>
    </message>
    <message>
        <source>no equilibrium even with level anchors: %1</source>
        <translation>固定点を同じ高さにしても平衡がありません：%1</translation>
    </message>
    <message>
        <source>followed from u = %1, the equilibrium ends near u = %2: %3</source>
        <translation>u = %1 から追跡した平衡が u = %2 付近で途切れます：%3</translation>
    </message>
    <message>
        <source>no failure</source>
        <translation>失敗なし</translation>
    </message>
    <message>
        <source>an anchor would lie inside the ball (d_i &lt;= R)</source>
        <translation>固定点がボールの内部に入ります（d_i &lt;= R）</translation>
    </message>
    <message>
        <source>an anchor lies straight above the ball&apos;s centre (h_i = 0), where the strand&apos;s plane is undefined</source>
        <translation>固定点がボール中心の真上にあり（h_i = 0）、ストランドの平面が定まりません</translation>
    </message>
    <message>
        <source>the cloth lengths cannot be met: no ball position makes all three strands as long as the cloth from the contact point to its corners</source>
        <translation>布の長さを満たせません：3 本のストランドがすべて接触点から布の角までの長さと等しくなるボール位置がありません</translation>
    </message>
    <message>
        <source>the three strand tangents are coplanar, so the cloth cannot carry the ball&apos;s weight</source>
        <translation>3 本のストランドの接線が同一平面上にあるため、布がボールの重さを支えられません</translation>
    </message>
    <message>
        <source>a non-finite value appeared in the solve</source>
        <translation>求解中に非有限値が現れました</translation>
    </message>
    <message>
        <source>unknown failure</source>
        <translation>不明な失敗</translation>
    </message>
    <message>
        <source>P = %1 mm exceeds the travel limit of %2 mm at f = %3 Hz; for %4 °/s use f ≥ %5 Hz (higher f shrinks the circle but makes slip on the cloth more likely)</source>
        <translation>f = %3 Hz では P = %1 mm がストローク上限 %2 mm を超えます。%4 °/s には f ≥ %5 Hz を使ってください（f を上げると円は小さくなりますが、布の上で滑りやすくなります）</translation>
    </message>
    <message>
        <source>C = %1 mm is beyond the ~%2 mm where the linear map holds; the real circle will differ from the plan (try Exact inverse)</source>
        <translation>C = %1 mm は線形写像が成り立つ約 %2 mm を超えています。実際の円は計画と異なります（「厳密逆解」を試してください）</translation>
    </message>
    <message>
        <source>the ball turns %1° per cycle, 180° or more: the net rotation of one cycle cannot tell the spin&apos;s size or sign; raise f</source>
        <translation>ボールが 1 周期に %1° 回転し、180° 以上です：1 周期の正味の回転からは回転の大きさも向きも判別できません。f を上げてください</translation>
    </message>
    <message>
        <source>the fingers must move at up to %1 mm/s at f = %2 Hz, faster than the hand&apos;s limit of %3 mm/s: the hand slows them, the circle shrinks and the spin falls short</source>
        <translation>f = %2 Hz では指を最大 %1 mm/s で動かす必要があり、ハンドの上限 %3 mm/s を超えます：ハンドが減速するため円が小さくなり、回転が不足します</translation>
    </message>
    <message>
        <source>unknown warning</source>
        <translation>不明な警告</translation>
    </message>
    <message>
        <source>the grid of inputs is not usable</source>
        <translation>入力グリッドが使用できません</translation>
    </message>
    <message>
        <source>only %1 of %2 grid inputs have an equilibrium: too few to fit k and B</source>
        <translation>平衡があるのはグリッド入力 %2 個中 %1 個のみです：k と B をフィットするには少なすぎます</translation>
    </message>
    <message>
        <source>Levenberg-Marquardt found no usable k and B</source>
        <translation>Levenberg-Marquardt 法で使用可能な k と B が見つかりませんでした</translation>
    </message>
    <message>
        <source>Fit cancelled; the previous k and B stay in use.</source>
        <translation>フィットを中止しました。以前の k と B を引き続き使用します。</translation>
    </message>
    <message>
        <source>unknown fit status</source>
        <translation>不明なフィット状態</translation>
    </message>
    <message>
        <source>the target is not finite</source>
        <translation>目標が有限値ではありません</translation>
    </message>
    <message>
        <source>no usable start (linear map or equilibrium)</source>
        <translation>使用可能な初期値がありません（線形写像・平衡のいずれも）</translation>
    </message>
    <message>
        <source>no equilibrium near the linear inverse: %1</source>
        <translation>線形逆解の近くに平衡がありません：%1</translation>
    </message>
    <message>
        <source>the equilibrium map is singular at u = %1</source>
        <translation>平衡写像が u = %1 で特異です</translation>
    </message>
    <message>
        <source>out of reach: the closest equilibrium found is %1 mm off</source>
        <translation>到達不能：見つかった最も近い平衡でも %1 mm ずれています</translation>
    </message>
    <message>
        <source>Newton&apos;s method did not converge (%1 mm off)</source>
        <translation>ニュートン法が収束しませんでした（ずれ %1 mm）</translation>
    </message>
    <message>
        <source>the plan&apos;s inputs are not usable</source>
        <translation>計画の入力が使用できません</translation>
    </message>
    <message>
        <source>the orbit never repeats, so no period can be sampled</source>
        <translation>軌道が周期的に繰り返さないため、周期をサンプリングできません</translation>
    </message>
    <message>
        <source>no exact inverse at t = %1 s, Xcr = %2: %3</source>
        <translation>t = %1 s、Xcr = %2 で厳密逆解がありません：%3</translation>
    </message>
    <message>
        <source>between its %1 points the input misses the orbit by up to %2 mm: use more points</source>
        <translation>%1 点の間で入力が軌道から最大 %2 mm ずれます：点数を増やしてください</translation>
    </message>
    <message>
        <source>the ball radius R must be positive, got %1 mm</source>
        <translation>ボールの半径 R は正でなければなりません（値：%1 mm）</translation>
    </message>
    <message>
        <source>the linear map&apos;s gain k must be positive, got %1</source>
        <translation>線形写像のゲイン k は正でなければなりません（値：%1）</translation>
    </message>
    <message>
        <source>the target spin must be a finite number of deg/s</source>
        <translation>目標スピンは有限の deg/s でなければなりません</translation>
    </message>
    <message>
        <source>the target spin must be 0 or more (the clockwise circle spins the ball counter-clockwise), got %1 deg/s</source>
        <translation>目標スピンは 0 以上でなければなりません（時計回りの円はボールを反時計回りにスピンさせます）（値：%1 deg/s）</translation>
    </message>
    <message>
        <source>the circle frequency f must be positive, got %1 Hz</source>
        <translation>円の周波数 f は正でなければなりません（値：%1 Hz）</translation>
    </message>
    <message>
        <source>the travel limit must be positive, got %1 mm</source>
        <translation>ストローク制限は正でなければなりません（値：%1 mm）</translation>
    </message>
    <message>
        <source>the speed limit must be 0 (none) or more, got %1 mm/s</source>
        <translation>速度制限は 0（なし）以上でなければなりません（値：%1 mm/s）</translation>
    </message>
    <message>
        <source>the matrix B must be invertible, got det(B) = %1</source>
        <translation>行列 B は正則でなければなりません（det(B) = %1）</translation>
    </message>
    <message>
        <source>the cloth side A = %1 mm cannot hold the ball with the fingertip spacing a = %2 mm: the cloth must be larger than the fingertip triangle (A &gt; a) to wrap the ball</source>
        <translation>布の辺 A = %1 mm では、指先の間隔 a = %2 mm でボールを支えられません。ボールを包むには布が指先の三角形より大きくなければなりません（A &gt; a）</translation>
    </message>
    <message>
        <source>the fingertip spacing a</source>
        <translation>指先の間隔 a</translation>
    </message>
    <message>
        <source>the cloth side A</source>
        <translation>布の辺 A</translation>
    </message>
    <message>
        <source>the ball radius R</source>
        <translation>ボールの半径 R</translation>
    </message>
    <message>
        <source>the ball mass M</source>
        <translation>ボールの質量 M</translation>
    </message>
    <message>
        <source>gravity g</source>
        <translation>重力加速度 g</translation>
    </message>
    <message>
        <source>the fixed fingertip height z3</source>
        <translation>固定指先の高さ z3</translation>
    </message>
    <message>
        <source>a parameter</source>
        <translation>パラメータ</translation>
    </message>
    <message>
        <source>%1 must be a finite number, got %2</source>
        <translation>%1 は有限の数値でなければなりません（値：%2）</translation>
    </message>
    <message>
        <source>%1 must be more than 0, got %2</source>
        <translation>%1 は 0 より大きくなければなりません（値：%2）</translation>
    </message>
    <message>
        <source>k = %1
B = [[%2, %3], [%4, %5]]
RMSE %6 mm over %7 of %8 inputs (%9 s)</source>
        <translation>k = %1
B = [[%2, %3], [%4, %5]]
RMSE %6 mm（%8 入力中 %7、%9 秒）</translation>
    </message>
</context>
<context>
    <name>ballcloth::widgets::OrbitPanel</name>
    <message>
        <source>Learn the path (iterative learning)</source>
        <translation>経路を学習（反復学習制御）</translation>
    </message>
    <message>
        <source>Correct the commanded contact path cycle by cycle from the measured tracking error</source>
        <translation>測定した追従誤差から、指令する接触点の経路を周期ごとに補正します</translation>
    </message>
    <message>
        <source>Repeats every %1 s</source>
        <translation>%1 秒ごとに繰り返し</translation>
    </message>
    <message>
        <source>Direction φ</source>
        <translation>方向 φ</translation>
    </message>
    <message>
        <source>Aspect η (Y/X)</source>
        <translation>縦横比 η (Y/X)</translation>
    </message>
    <message>
        <source>Frequency ratio κ</source>
        <translation>周波数比 κ</translation>
    </message>
    <message>
        <source>(no shape parameter)</source>
        <translation>（形状パラメータなし）</translation>
    </message>
    <message>
        <source>Line</source>
        <translation>直線</translation>
    </message>
    <message>
        <source>Ellipse</source>
        <translation>楕円</translation>
    </message>
    <message>
        <source>Lissajous</source>
        <translation>リサジュー</translation>
    </message>
    <message>
        <source>Circle</source>
        <translation>円</translation>
    </message>
    <message>
        <source>Shape</source>
        <translation>形状</translation>
    </message>
    <message>
        <source>Paper&apos;s values</source>
        <translation>論文の値</translation>
    </message>
    <message>
        <source>Amplitude</source>
        <translation>振幅</translation>
    </message>
    <message>
        <source>Frequency f</source>
        <translation>周波数 f</translation>
    </message>
    <message>
        <source>Contact estimate</source>
        <translation>接触点の推定</translation>
    </message>
    <message>
        <source>The estimate of the contact point the run&apos;s tracking figures use and the learning learns from</source>
        <translation>実行の追従誤差に使い、学習が学ぶ接触点の推定</translation>
    </message>
    <message>
        <source>Fused (servos and gyro)</source>
        <translation>融合（サーボとジャイロ）</translation>
    </message>
    <message>
        <source>Gyro (dead reckoning)</source>
        <translation>ジャイロ（推測航法）</translation>
    </message>
    <message>
        <source>Kinematic (servo heights)</source>
        <translation>運動学（サーボの高さ）</translation>
    </message>
</context>
<context>
    <name>ballcloth::widgets::OrbitPlot</name>
    <message>
        <source>Wheel: zoom. Double-click: automatic range. Right-click: choose the estimate of the contact point.</source>
        <translation>ホイール：ズーム。ダブルクリック：自動範囲。右クリック：接触点の推定を選択。</translation>
    </message>
    <message>
        <source>Contact point orbit</source>
        <translation>接触点の軌道</translation>
    </message>
    <message>
        <source> (paused)</source>
        <translation>（一時停止中）</translation>
    </message>
    <message>
        <source>Xc (mm)</source>
        <translation>Xc (mm)</translation>
    </message>
    <message>
        <source>Yc (mm)</source>
        <translation>Yc (mm)</translation>
    </message>
    <message>
        <source>reference Xcr</source>
        <translation>目標 Xcr</translation>
    </message>
    <message>
        <source>commanded Xc</source>
        <translation>指令 Xc</translation>
    </message>
    <message>
        <source>Measured: Xce, the gyro&apos;s dead reckoning</source>
        <translation>計測：Xce、ジャイロによる推測航法</translation>
    </message>
    <message>
        <source>Measured: Xck, the equilibrium at the servos&apos; heights</source>
        <translation>計測：Xck、サーボの高さでの平衡</translation>
    </message>
    <message>
        <source>Measured: Xcf, fused (servos&apos; position, gyro&apos;s fast motion)</source>
        <translation>計測：Xcf、融合（位置はサーボ、速い動きはジャイロ）</translation>
    </message>
    <message>
        <source>gyro Xce</source>
        <translation>ジャイロ Xce</translation>
    </message>
    <message>
        <source>kinematic Xck</source>
        <translation>運動学 Xck</translation>
    </message>
    <message>
        <source>fused Xcf</source>
        <translation>融合 Xcf</translation>
    </message>
    <message>
        <source>, slip %1</source>
        <translation>、滑り指標 %1</translation>
    </message>
</context>
<context>
    <name>ballcloth::widgets::ParametersPanel</name>
    <message>
        <source>Not a usable geometry: %1</source>
        <translation>使用できない形状です：%1</translation>
    </message>
    <message>
        <source>Fitting k and B for a = %1 mm, R = %2 mm…</source>
        <translation>a = %1 mm、R = %2 mm の k と B をフィット中…</translation>
    </message>
    <message>
        <source>Fit failed: %1</source>
        <translation>フィットに失敗しました：%1</translation>
    </message>
    <message>
        <source>Load calibration</source>
        <translation>キャリブレーションを読み込む</translation>
    </message>
    <message>
        <source>Calibration (*.json)</source>
        <translation>キャリブレーション (*.json)</translation>
    </message>
    <message>
        <source>Could not load %1: %2</source>
        <translation>%1 を読み込めませんでした：%2</translation>
    </message>
    <message>
        <source>Loaded %1</source>
        <translation>%1 を読み込みました</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>保存されていません：%1</translation>
    </message>
    <message>
        <source>Save calibration</source>
        <translation>キャリブレーションを保存</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 を保存しました</translation>
    </message>
    <message>
        <source>Could not save %1: %2</source>
        <translation>%1 を保存できませんでした：%2</translation>
    </message>
    <message>
        <source>Geometry</source>
        <translation>形状</translation>
    </message>
    <message>
        <source>Fingertip spacing a</source>
        <translation>指先間隔 a</translation>
    </message>
    <message>
        <source>Cloth side A</source>
        <translation>布の辺 A</translation>
    </message>
    <message>
        <source>Ball radius R</source>
        <translation>ボール半径 R</translation>
    </message>
    <message>
        <source>Linear map Xc = k B u</source>
        <translation>線形写像 Xc = k B u</translation>
    </message>
    <message>
        <source>Servo calibration</source>
        <translation>サーボのキャリブレーション</translation>
    </message>
    <message>
        <source>Zero (ticks)</source>
        <translation>ゼロ点（tick）</translation>
    </message>
    <message>
        <source>Sign</source>
        <translation>符号</translation>
    </message>
    <message>
        <source>mm per tick</source>
        <translation>mm/tick</translation>
    </message>
    <message>
        <source>Finger 1</source>
        <translation>指 1</translation>
    </message>
    <message>
        <source>Finger 2</source>
        <translation>指 2</translation>
    </message>
    <message>
        <source>Load…</source>
        <translation>読み込み…</translation>
    </message>
    <message>
        <source>Save…</source>
        <translation>保存…</translation>
    </message>
    <message>
        <source>%v of %m inputs</source>
        <translation>%m 入力中 %v</translation>
    </message>
    <message>
        <source>No fit yet.</source>
        <translation>まだフィットしていません。</translation>
    </message>
    <message>
        <source>The k and B shown are for a = %1 mm, A = %2 mm, R = %3 mm.</source>
        <translation>表示中の k と B は a = %1 mm、A = %2 mm、R = %3 mm のものです。</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>キャンセル</translation>
    </message>
</context>
<context>
    <name>ballcloth::widgets::ReplayTimeline</name>
    <message>
        <source>Pause (Space)</source>
        <translation>一時停止（Space）</translation>
    </message>
    <message>
        <source>Play (Space)</source>
        <translation>再生（Space）</translation>
    </message>
    <message>
        <source>Step back one sample</source>
        <translation>1 サンプル戻る</translation>
    </message>
    <message>
        <source>Step forward one sample</source>
        <translation>1 サンプル進む</translation>
    </message>
    <message>
        <source>Seek</source>
        <translation>シーク</translation>
    </message>
    <message>
        <source>Playback speed</source>
        <translation>再生速度</translation>
    </message>
</context>
<context>
    <name>ballcloth::widgets::RunControl</name>
    <message>
        <source>Start</source>
        <translation>開始</translation>
    </message>
    <message>
        <source>Start the selected mode (F5)</source>
        <translation>選択したモードを開始（F5）</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>停止</translation>
    </message>
    <message>
        <source>Stop the run and hold the fingertips where they are (Shift+F5)</source>
        <translation>実行を停止し、指先をその位置に保持（Shift+F5）</translation>
    </message>
    <message>
        <source>Torque off</source>
        <translation>トルクオフ</translation>
    </message>
    <message>
        <source>Torque on</source>
        <translation>トルクオン</translation>
    </message>
    <message>
        <source>EMERGENCY STOP (Esc)</source>
        <translation>非常停止（Esc）</translation>
    </message>
    <message>
        <source>Torque off at once. The hand stays stopped until you reset.</source>
        <translation>ただちにトルクを切ります。リセットするまでハンドは停止したままです。</translation>
    </message>
    <message>
        <source>Reset stop</source>
        <translation>停止を解除</translation>
    </message>
    <message>
        <source>Emergency stop: torque OFF</source>
        <translation>非常停止：トルク オフ</translation>
    </message>
    <message>
        <source>Not connected</source>
        <translation>未接続</translation>
    </message>
    <message>
        <source>Torque ON</source>
        <translation>トルク オン</translation>
    </message>
    <message>
        <source>Replay: no torque to drive</source>
        <translation>再生中：駆動するトルクなし</translation>
    </message>
    <message>
        <source>Stopping…</source>
        <translation>停止中…</translation>
    </message>
    <message>
        <source>Emergency stop: turning the torque off…</source>
        <translation>非常停止：トルクをオフにしています…</translation>
    </message>
    <message>
        <source>Turning the torque on…</source>
        <translation>トルクをオンにしています…</translation>
    </message>
    <message>
        <source>Turning the torque off…</source>
        <translation>トルクをオフにしています…</translation>
    </message>
</context>
<context>
    <name>ballcloth::widgets::SpinPanel</name>
    <message>
        <source>Closed loop (adapt C and f)</source>
        <translation>閉ループ（C と f を適応）</translation>
    </message>
    <message>
        <source>Measure each cycle&apos;s spin with the IMU and adapt the circle radius C, then f, until the spin meets the target</source>
        <translation>各周期のスピンを IMU で測り、スピンが目標に達するまで円の半径 C、次に f を適応させます</translation>
    </message>
    <message>
        <source>Closed loop: C = %1 mm, f = %2 Hz, estimated spin efficiency %3</source>
        <translation>閉ループ：C = %1 mm、f = %2 Hz、推定スピン効率 %3</translation>
    </message>
    <message>
        <source>Saturated: the target needs more travel or finger speed than the hand allows up to the highest f; holding the best feasible circle</source>
        <translation>飽和：目標には、最大の f までの範囲でハンドが許す以上のストロークまたは指の速度が必要です。実行可能な最良の円を保持しています</translation>
    </message>
    <message>
        <source>Waiting for the first whole cycle</source>
        <translation>最初の 1 周期の完了を待っています</translation>
    </message>
    <message>
        <source>Below the noise floor: the gyro resolves a spin from %1 °/s in a cycle (its noise %2 °/s), more than the target; holding the planned circle</source>
        <translation>ノイズフロア以下：ジャイロが 1 周期で分解できるスピンは %1 °/s 以上（ノイズ %2 °/s）で、目標より大きいため、計画した円を保持しています</translation>
    </message>
    <message>
        <source>%1 cycles counted, %2 not (ramps, within the gyro&apos;s noise or the wrong way); noise floor %3 °/s</source>
        <translation>%1 周期を採用、%2 周期は不採用（移行中、ジャイロのノイズ内、または逆回転）；ノイズフロア %3 °/s</translation>
    </message>
    <message>
        <source>Waiting for the fitted map (k, B) of this geometry…</source>
        <translation>この形状のフィット結果（k, B）を待っています…</translation>
    </message>
    <message>
        <source>No plan: %1</source>
        <translation>計画なし：%1</translation>
    </message>
    <message>
        <source>Circle radius C</source>
        <translation>円の半径 C</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>Finger amplitude P1, P2</source>
        <translation>指の振幅 P1, P2</translation>
    </message>
    <message>
        <source>%1, %2 mm</source>
        <translation>%1, %2 mm</translation>
    </message>
    <message>
        <source>Phases</source>
        <translation>位相</translation>
    </message>
    <message>
        <source>%1°, %2°</source>
        <translation>%1°, %2°</translation>
    </message>
    <message>
        <source>Predicted angle per cycle</source>
        <translation>1 周期あたりの予測回転角</translation>
    </message>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>Axis tilt from vertical</source>
        <translation>回転軸の鉛直からの傾き</translation>
    </message>
    <message>
        <source>P = %1 mm exceeds the travel of ±%2 mm.</source>
        <translation>P = %1 mm がストローク ±%2 mm を超えています。</translation>
    </message>
    <message>
        <source>Use f = %1 Hz (lowest that fits)</source>
        <translation>f = %1 Hz を使う（収まる最小値）</translation>
    </message>
    <message>
        <source>Target spin rate</source>
        <translation>目標回転速度</translation>
    </message>
    <message>
        <source>Contact frequency f</source>
        <translation>接触点の周波数 f</translation>
    </message>
    <message>
        <source>Counter-clockwise spin about the vertical, seen from above</source>
        <translation>上から見て鉛直軸まわりの反時計回りの回転</translation>
    </message>
    <message>
        <source>Peak finger speed</source>
        <translation>指の最大速度</translation>
    </message>
    <message>
        <source>%1 mm/s</source>
        <translation>%1 mm/s</translation>
    </message>
    <message>
        <source>Exact inverse: %1</source>
        <translation>厳密逆解：%1</translation>
    </message>
    <message>
        <source>The exact input reaches %1 mm, beyond the travel of ±%2 mm.</source>
        <translation>厳密逆解の入力は %1 mm に達し、ストローク ±%2 mm を超えています。</translation>
    </message>
    <message>
        <source>Exact inverse</source>
        <translation>厳密逆解</translation>
    </message>
    <message>
        <source>planning…</source>
        <translation>計画中…</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>失敗</translation>
    </message>
    <message>
        <source>Exact input peaks z1, z2</source>
        <translation>厳密入力の最大値 z1, z2</translation>
    </message>
    <message>
        <source>Exact input peak speed</source>
        <translation>厳密入力の最大速度</translation>
    </message>
    <message>
        <source>Linear input would miss the circle by</source>
        <translation>線形入力での円からのずれ</translation>
    </message>
    <message>
        <source>Interpolation error (%1 points)</source>
        <translation>補間誤差（%1 点）</translation>
    </message>
    <message>
        <source>%1 µm</source>
        <translation>%1 µm</translation>
    </message>
    <message>
        <source>Plan the fingertip input through the exact equilibrium model instead of the linear map (better beyond C ≈ 10 mm)</source>
        <translation>線形写像の代わりに厳密な平衡モデルで指先入力を計画します（C ≈ 10 mm を超える場合に有効）</translation>
    </message>
    <message>
        <source>Plans with the identified model (k %1, spin efficiency %2).</source>
        <translation>同定モデルで計画しています（k %1、スピン効率 %2）。</translation>
    </message>
    <message>
        <source>The identified model cannot plan: %1</source>
        <translation>同定モデルでは計画できません：%1</translation>
    </message>
    <message>
        <source>To spin the ball at %1 °/s, the circle is planned for %2 °/s (the target over the spin efficiency).</source>
        <translation>ボールを %1 °/s で回すため、円は %2 °/s（目標 ÷ スピン効率）で計画します。</translation>
    </message>
    <message>
        <source>The fingers move %1 ms ahead of the circle to make up for the servo lag of %2 ms.</source>
        <translation>サーボの遅れ %2 ms を補うため、指は円より %1 ms 先行して動きます。</translation>
    </message>
    <message>
        <source>No plan</source>
        <translation>計画なし</translation>
    </message>
</context>
<context>
    <name>ballcloth::widgets::TimePlot</name>
    <message>
        <source>Wheel: zoom time. Drag while paused: pan. Double-click: reset zoom.</source>
        <translation>ホイール：時間軸ズーム。一時停止中にドラッグ：平行移動。ダブルクリック：ズームをリセット。</translation>
    </message>
    <message>
        <source> (paused)</source>
        <translation>（一時停止中）</translation>
    </message>
    <message>
        <source>t (s)</source>
        <translation>t (s)</translation>
    </message>
</context>
<context>
    <name>ballcloth::widgets::TimePlots</name>
    <message>
        <source>Xc</source>
        <translation>Xc</translation>
    </message>
    <message>
        <source>reference</source>
        <translation>目標</translation>
    </message>
    <message>
        <source>measured</source>
        <translation>計測</translation>
    </message>
    <message>
        <source>Yc</source>
        <translation>Yc</translation>
    </message>
    <message>
        <source>Spin rate</source>
        <translation>回転速度</translation>
    </message>
    <message>
        <source>target</source>
        <translation>目標</translation>
    </message>
    <message>
        <source>Ball orientation</source>
        <translation>ボールの姿勢</translation>
    </message>
    <message>
        <source>roll</source>
        <translation>ロール</translation>
    </message>
    <message>
        <source>pitch</source>
        <translation>ピッチ</translation>
    </message>
    <message>
        <source>yaw</source>
        <translation>ヨー</translation>
    </message>
    <message>
        <source>plots disagree on the visible samples (%1 vs %2 rows)</source>
        <translation>表示中のサンプル数がプロット間で一致しません（%1 行と %2 行）</translation>
    </message>
    <message>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <source>deg/s</source>
        <translation>deg/s</translation>
    </message>
    <message>
        <source>deg</source>
        <translation>deg</translation>
    </message>
</context>
<context>
    <name>ballcloth::widgets::VtkThreadHost</name>
    <message>
        <source>The 3-D view cannot read back its image (no OpenGL?).</source>
        <translation>3D ビューの画像を読み出せません（OpenGL が使えない可能性があります）。</translation>
    </message>
    <message>
        <source>The 3-D view did not render within 10 s.</source>
        <translation>3D ビューが 10 秒以内に描画されませんでした。</translation>
    </message>
    <message>
        <source>The 3-D view did not render within %1 ms.</source>
        <translation>3D ビューが %1 ミリ秒以内に描画されませんでした。</translation>
    </message>
    <message>
        <source>No 3-D view: it needs OpenGL, and without an X display (DISPLAY is not set) there is none. Everything else works.</source>
        <translation>3D ビューはありません：OpenGL が必要ですが、X ディスプレイがない（DISPLAY が設定されていない）ため使えません。ほかはすべて動作します。</translation>
    </message>
    <message>
        <source>No 3-D view: it needs OpenGL, and the X display %1 does not answer. Everything else works.</source>
        <translation>3D ビューはありません：OpenGL が必要ですが、X ディスプレイ %1 が応答しません。ほかはすべて動作します。</translation>
    </message>
    <message>
        <source>No 3-D view: the X display %1 offers no OpenGL (GLX). Everything else works.</source>
        <translation>3D ビューはありません：X ディスプレイ %1 には OpenGL（GLX）がありません。ほかはすべて動作します。</translation>
    </message>
    <message>
        <source>No 3-D view: the X display %1 has no OpenGL configuration the view can draw with. Everything else works.</source>
        <translation>3D ビューはありません：X ディスプレイ %1 には、ビューが描画に使える OpenGL の設定がありません。ほかはすべて動作します。</translation>
    </message>
</context>
<context>
    <name>ballcloth::widgets::FingertipZeroPage</name>
    <message>
        <source>Fingertip zero and direction</source>
        <translation>指先のゼロ点と向き</translation>
    </message>
    <message>
        <source>Level the cloth</source>
        <translation>布を水平にする</translation>
    </message>
    <message>
        <source>Finger %1</source>
        <translation>指 %1</translation>
    </message>
    <message>
        <source>+%1 mm</source>
        <translation>+%1 mm</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>not read yet</source>
        <translation>未読み取り</translation>
    </message>
    <message>
        <source>Keys: Up/Down move finger 1, Page Up/Page Down finger 2 by 0.1 mm; with Shift by 1 mm.</source>
        <translation>キー: ↑/↓ で指 1、Page Up/Page Down で指 2 を 0.1 mm 動かします（Shift 併用で 1 mm）。</translation>
    </message>
    <message>
        <source>Set zero here</source>
        <translation>ここをゼロ点にする</translation>
    </message>
    <message>
        <source>Direction</source>
        <translation>向き</translation>
    </message>
    <message>
        <source>Check direction (each fingertip up 2 mm and back)</source>
        <translation>向きを確認（各指先を 2 mm 上げて戻す）</translation>
    </message>
    <message>
        <source>Did finger %1 rise?</source>
        <translation>指 %1 は上がりましたか？</translation>
    </message>
    <message>
        <source>It rose</source>
        <translation>上がった</translation>
    </message>
    <message>
        <source>It went down</source>
        <translation>下がった</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Pinion pitch radius</source>
        <translation>ピニオンのピッチ半径</translation>
    </message>
    <message>
        <source>%1 ticks (%2 mm from zero)</source>
        <translation>%1 ティック（ゼロ点から %2 mm）</translation>
    </message>
    <message>
        <source>Finger %1 did not move: %2</source>
        <translation>指 %1 は動きませんでした: %2</translation>
    </message>
    <message>
        <source>Finger %1 moved to %2 ticks.</source>
        <translation>指 %1 は %2 ティックへ移動しました。</translation>
    </message>
    <message>
        <source>The zero was not set: %1</source>
        <translation>ゼロ点は設定されませんでした: %1</translation>
    </message>
    <message>
        <source>Zero set: finger 1 at %1 ticks, finger 2 at %2 ticks.</source>
        <translation>ゼロ点を設定しました: 指 1 は %1 ティック、指 2 は %2 ティック。</translation>
    </message>
    <message>
        <source>Watch the fingertips: each moves up 2 mm and back.</source>
        <translation>指先を見ていてください。それぞれ 2 mm 上がってから戻ります。</translation>
    </message>
    <message>
        <source>Finger %1 could not be checked: %2</source>
        <translation>指 %1 を確認できませんでした: %2</translation>
    </message>
    <message>
        <source>Finger %1 moved %2 ticks up and back.</source>
        <translation>指 %1 は %2 ティック上がって戻りました。</translation>
    </message>
    <message>
        <source>Say for each finger whether it rose.</source>
        <translation>各指が上がったかどうかを答えてください。</translation>
    </message>
    <message>
        <source>Finger %1: sign %2.</source>
        <translation>指 %1: 符号 %2。</translation>
    </message>
    <message>
        <source>With torque on, jog each fingertip until the cloth is level, then set the zero. Then check that each fingertip rises when asked to. Leaving this page turns the torque off and frees the servo bus.</source>
        <translation>トルクをオンにして布が水平になるまで各指先を寸動し、ゼロ点を設定します。次に、各指先が指示どおりに上がることを確認します。このページを離れるとトルクをオフにし、サーボバスを解放します。</translation>
    </message>
    <message>
        <source>No servo bus port chosen: pick it on the Ports page.</source>
        <translation>サーボバスのポートが選ばれていません：ポートのページで選んでください。</translation>
    </message>
    <message>
        <source>The servo bus could not be opened: %1</source>
        <translation>サーボバスを開けませんでした：%1</translation>
    </message>
    <message>
        <source>Torque off; %1 is free for the hand.</source>
        <translation>トルクをオフにしました。%1 はハンドが使えます。</translation>
    </message>
</context>
<context>
    <name>ballcloth::widgets::ImuSetupPage</name>
    <message>
        <source>IMU</source>
        <translation>IMU</translation>
    </message>
    <message>
        <source>Find the IMU in the ball, set its output rate, and measure its gyro bias and mounting tilt with the ball at rest.</source>
        <translation>ボール内の IMU を見つけて出力レートを設定し、ボールを静止させたままジャイロのバイアスと取り付けの傾きを測定します。</translation>
    </message>
    <message>
        <source>Link</source>
        <translation>接続</translation>
    </message>
    <message>
        <source>Find the IMU</source>
        <translation>IMU を探す</translation>
    </message>
    <message>
        <source>not checked yet</source>
        <translation>未確認</translation>
    </message>
    <message>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
    <message>
        <source>Set and save the rate</source>
        <translation>レートを設定して保存</translation>
    </message>
    <message>
        <source>Output rate</source>
        <translation>出力レート</translation>
    </message>
    <message>
        <source>At rest (leave the ball and the fingertips still)</source>
        <translation>静止時（ボールと指先を動かさないでください）</translation>
    </message>
    <message>
        <source> s</source>
        <translation> 秒</translation>
    </message>
    <message>
        <source>Measure for</source>
        <translation>測定時間</translation>
    </message>
    <message>
        <source>Measure gyro bias</source>
        <translation>ジャイロのバイアスを測定</translation>
    </message>
    <message>
        <source>bias %1 deg/s (not measured)</source>
        <translation>バイアス %1 deg/s（未測定）</translation>
    </message>
    <message>
        <source>Measure mounting tilt</source>
        <translation>取り付けの傾きを測定</translation>
    </message>
    <message>
        <source>roll %1 deg, pitch %2 deg (not measured)</source>
        <translation>ロール %1 deg、ピッチ %2 deg（未測定）</translation>
    </message>
    <message>
        <source>Choose the IMU&apos;s port first.</source>
        <translation>先に IMU のポートを選んでください。</translation>
    </message>
    <message>
        <source>Looking for the IMU on %1…</source>
        <translation>%1 で IMU を探しています…</translation>
    </message>
    <message>
        <source>Setting the output rate…</source>
        <translation>出力レートを設定しています…</translation>
    </message>
    <message>
        <source>Measuring for %1 s: keep the ball and the fingertips still…</source>
        <translation>%1 秒間測定しています。ボールと指先を動かさないでください…</translation>
    </message>
    <message>
        <source>The IMU was not found: %1</source>
        <translation>IMU が見つかりません: %1</translation>
    </message>
    <message>
        <source>%1 baud, %2 Hz (setting %3 Hz); in 1 s: %4 acceleration, %5 angular velocity, %6 angle frames, %7 checksum errors</source>
        <translation>%1 baud、%2 Hz（設定 %3 Hz）。1 秒間に加速度 %4、角速度 %5、角度 %6 フレーム、チェックサムエラー %7</translation>
    </message>
    <message>
        <source>The IMU answers at %1 baud but sent no gyro frames.</source>
        <translation>IMU は %1 baud で応答しましたが、ジャイロのフレームを送ってきません。</translation>
    </message>
    <message>
        <source>IMU found.</source>
        <translation>IMU が見つかりました。</translation>
    </message>
    <message>
        <source>The IMU did not take the rate of %1 Hz: it sends at %2 Hz. Try again.</source>
        <translation>IMU は %1 Hz のレートを受け付けませんでした（%2 Hz で送信中）。もう一度試してください。</translation>
    </message>
    <message>
        <source>Output rate set to %1 Hz and saved.</source>
        <translation>出力レートを %1 Hz に設定して保存しました。</translation>
    </message>
    <message>
        <source>Refused: the ball moved during the measurement. Leave it and the fingertips still and measure again.</source>
        <translation>却下: 測定中にボールが動きました。ボールと指先を動かさずに、もう一度測定してください。</translation>
    </message>
    <message>
        <source>Refused: the IMU stopped sending for %1 s during the measurement. Check its power and link, then measure again.</source>
        <translation>却下: 測定中に IMU の送信が %1 秒間止まりました。電源と接続を確認してから、もう一度測定してください。</translation>
    </message>
    <message>
        <source>Refused: only %1 readings came. Measure for longer.</source>
        <translation>却下: 読み取りが %1 件しかありません。測定時間を長くしてください。</translation>
    </message>
    <message>
        <source>bias %1 deg/s, spread %2 deg/s, %3 samples</source>
        <translation>バイアス %1 deg/s、ばらつき %2 deg/s、%3 サンプル</translation>
    </message>
    <message>
        <source>Gyro bias measured.</source>
        <translation>ジャイロのバイアスを測定しました。</translation>
    </message>
    <message>
        <source>roll %1 deg, pitch %2 deg, %3 samples</source>
        <translation>ロール %1 deg、ピッチ %2 deg、%3 サンプル</translation>
    </message>
    <message>
        <source>Mounting tilt measured.</source>
        <translation>取り付けの傾きを測定しました。</translation>
    </message>
</context>
<context>
    <name>ballcloth::widgets::SaveProfilePage</name>
    <message>
        <source>Save profile</source>
        <translation>プロファイルを保存</translation>
    </message>
    <message>
        <source>Keep everything this bench needs in one profile file.</source>
        <translation>このベンチに必要なすべてを 1 つのプロファイルファイルに保存します。</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>参照…</translation>
    </message>
    <message>
        <source>Save</source>
        <translation>保存</translation>
    </message>
    <message>
        <source>Profile file</source>
        <translation>プロファイルファイル</translation>
    </message>
    <message>
        <source>Save bench profile</source>
        <translation>ベンチプロファイルを保存</translation>
    </message>
    <message>
        <source>Bench profiles (*.json)</source>
        <translation>ベンチプロファイル (*.json)</translation>
    </message>
    <message>
        <source>not set</source>
        <translation>未設定</translation>
    </message>
    <message>
        <source>Servo bus: %1 (USB serial %2), %3 baud</source>
        <translation>サーボバス: %1（USB シリアル %2）、%3 baud</translation>
    </message>
    <message>
        <source>IMU: %1 (USB serial %2), %3, %4 Hz</source>
        <translation>IMU: %1（USB シリアル %2）、%3、%4 Hz</translation>
    </message>
    <message>
        <source>baud detected at start</source>
        <translation>baud は起動時に検出</translation>
    </message>
    <message>
        <source>%1 baud</source>
        <translation>%1 baud</translation>
    </message>
    <message>
        <source>Finger %1: servo %2, zero %3 ticks, sign %4, %5 mm per tick (pinion radius %6 mm)</source>
        <translation>指 %1: サーボ %2、ゼロ点 %3 ティック、符号 %4、1 ティックあたり %5 mm（ピニオン半径 %6 mm）</translation>
    </message>
    <message>
        <source>Gyro bias: (%1, %2, %3) deg/s</source>
        <translation>ジャイロのバイアス: (%1, %2, %3) deg/s</translation>
    </message>
    <message>
        <source>Mounting tilt: roll %1 deg, pitch %2 deg</source>
        <translation>取り付けの傾き: ロール %1 deg、ピッチ %2 deg</translation>
    </message>
    <message>
        <source>Choose a file for the profile.</source>
        <translation>プロファイルのファイルを選んでください。</translation>
    </message>
    <message>
        <source>Not saved: the file there cannot be read (%1). Save again to replace it.</source>
        <translation>保存していません: その場所のファイルを読めません（%1）。置き換えるには、もう一度保存してください。</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>保存していません: %1</translation>
    </message>
    <message>
        <source>Saved to %1.</source>
        <translation>%1 に保存しました。</translation>
    </message>
</context>
<context>
    <name>ballcloth::widgets::BenchSetupWizard</name>
    <message>
        <source>Bench set-up</source>
        <translation>ベンチのセットアップ</translation>
    </message>
</context>
<context>
    <name>ballcloth::widgets::PortsPage</name>
    <message>
        <source>Ports</source>
        <translation>ポート</translation>
    </message>
    <message>
        <source>Choose the port of the servo bus (the USB adapter of the Dynamixel servos) and the port of the IMU. A simulator&apos;s link can be typed in.</source>
        <translation>サーボバスのポート（Dynamixel サーボの USB アダプタ）と IMU のポートを選んでください。シミュレータのリンクは入力できます。</translation>
    </message>
    <message>
        <source>Refresh list</source>
        <translation>一覧を更新</translation>
    </message>
    <message>
        <source>Servo bus port:</source>
        <translation>サーボバスのポート:</translation>
    </message>
    <message>
        <source>USB serial number:</source>
        <translation>USB シリアル番号:</translation>
    </message>
    <message>
        <source>IMU port:</source>
        <translation>IMU のポート:</translation>
    </message>
    <message>
        <source>none (not a USB port, or not listed)</source>
        <translation>なし（USB ポートでないか、一覧にありません）</translation>
    </message>
    <message>
        <source>No serial ports are listed. Type the port&apos;s path (a simulator&apos;s link is not listed).</source>
        <translation>シリアルポートが見つかりません。ポートのパスを入力してください（シミュレータのリンクは一覧に出ません）。</translation>
    </message>
    <message>
        <source>Choose or type the servo bus port.</source>
        <translation>サーボバスのポートを選ぶか入力してください。</translation>
    </message>
    <message>
        <source>The servo bus and the IMU need two different ports.</source>
        <translation>サーボバスと IMU には別々のポートが必要です。</translation>
    </message>
</context>
<context>
    <name>ballcloth::widgets::ServosPage</name>
    <message>
        <source>Servos</source>
        <translation>サーボ</translation>
    </message>
    <message>
        <source>Find the servos at whatever ID and baud they have, then give them the IDs, baud and position limits ballcloth expects.</source>
        <translation>ID とボーレートが何であってもサーボを見つけ、ballcloth が期待する ID、ボーレート、位置リミットを設定します。</translation>
    </message>
    <message>
        <source>Scan the bus</source>
        <translation>バスをスキャン</translation>
    </message>
    <message>
        <source>The highest ID to wait for after each PING; a lower one scans faster.</source>
        <translation>各 PING の後に応答を待つ最大の ID。小さいほどスキャンが速くなります。</translation>
    </message>
    <message>
        <source>ID</source>
        <translation>ID</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>モデル</translation>
    </message>
    <message>
        <source>Firmware</source>
        <translation>ファームウェア</translation>
    </message>
    <message>
        <source>Baud</source>
        <translation>ボーレート</translation>
    </message>
    <message>
        <source>Set ID</source>
        <translation>ID を設定</translation>
    </message>
    <message>
        <source>Set baud</source>
        <translation>ボーレートを設定</translation>
    </message>
    <message>
        <source>Set limits</source>
        <translation>リミットを設定</translation>
    </message>
    <message>
        <source>Torque off</source>
        <translation>トルクオフ</translation>
    </message>
    <message>
        <source>The servo goes limp: hold what it carries. ID, baud and limits can only be written with torque off.</source>
        <translation>サーボの力が抜けます。支えているものを手で保持してください。ID、ボーレート、リミットはトルクオフの時だけ書き込めます。</translation>
    </message>
    <message>
        <source>up to ID</source>
        <translation>最大 ID</translation>
    </message>
    <message>
        <source>Selected servo</source>
        <translation>選択したサーボ</translation>
    </message>
    <message>
        <source>New ID:</source>
        <translation>新しい ID:</translation>
    </message>
    <message>
        <source>New baud:</source>
        <translation>新しいボーレート:</translation>
    </message>
    <message>
        <source>Position limits (ticks):</source>
        <translation>位置リミット（ティック）:</translation>
    </message>
    <message>
        <source>Choose the servo bus port on the Ports page first.</source>
        <translation>先に「ポート」ページでサーボバスのポートを選んでください。</translation>
    </message>
    <message>
        <source>Servo bus: %1. Press Scan the bus.</source>
        <translation>サーボバス: %1。「バスをスキャン」を押してください。</translation>
    </message>
    <message>
        <source>Scanning %1 at %2 bauds (about %3 s)…</source>
        <translation>%1 を %2 種類のボーレートでスキャン中（約 %3 秒）…</translation>
    </message>
    <message>
        <source>Two servos answer at ID %1 (%2 baud).</source>
        <translation>ID %1 に 2 台のサーボが応答しています（%2 bps）。</translation>
    </message>
    <message>
        <source>Garbled answers at %1 baud: two servos may share an ID.</source>
        <translation>%1 bps で応答が乱れています。2 台のサーボが同じ ID を持っている可能性があります。</translation>
    </message>
    <message>
        <source>Connect one servo at a time, scan, and give each its own ID; then connect them together again.</source>
        <translation>サーボを 1 台ずつ接続してスキャンし、それぞれに別の ID を設定してから、再びまとめて接続してください。</translation>
    </message>
    <message>
        <source>The servo bus port could not be opened. Check the port on the Ports page, that no other program holds it, and your permission to use it.</source>
        <translation>サーボバスのポートを開けません。「ポート」ページのポート、他のプログラムが使用していないこと、使用権限を確認してください。</translation>
    </message>
    <message>
        <source>No servo answered at any baud (tried %1). Check the servos&apos; power, the bus cable and the adapter.</source>
        <translation>どのボーレートでもサーボが応答しませんでした（試したボーレート: %1）。サーボの電源、バスケーブル、アダプタを確認してください。</translation>
    </message>
    <message>
        <source>ballcloth expects servos %1 at one baud: give the servos these IDs.</source>
        <translation>ballcloth は同じボーレートのサーボ %1 を必要とします。サーボにこれらの ID を設定してください。</translation>
    </message>
    <message>
        <source>Talking to servo %1…</source>
        <translation>サーボ %1 と通信中…</translation>
    </message>
    <message>
        <source>Done, and checked: the servo answers as set.</source>
        <translation>完了し、確認しました。サーボは設定どおりに応答します。</translation>
    </message>
    <message>
        <source>The servo&apos;s torque is on: ID, baud and limits can only be written with torque off. Press Torque off (the servo goes limp: hold what it carries) and try again.</source>
        <translation>サーボのトルクがオンです。ID、ボーレート、リミットはトルクオフの時だけ書き込めます。「トルクオフ」を押して（サーボの力が抜けるので、支えているものを保持してください）やり直してください。</translation>
    </message>
    <message>
        <source>Another servo already answers at that ID: choose a free one.</source>
        <translation>その ID には別のサーボがすでに応答しています。空いている ID を選んでください。</translation>
    </message>
    <message>
        <source>That value is not possible: the limits need 0 ≤ min ≤ max ≤ 4095, and a new ID or baud must differ from the present one.</source>
        <translation>その値は設定できません。リミットは 0 ≤ 最小 ≤ 最大 ≤ 4095 で、新しい ID やボーレートは現在の値と異なる必要があります。</translation>
    </message>
    <message>
        <source>The change went out, but the servo does not answer as set: scan the bus to find it.</source>
        <translation>変更は送信されましたが、サーボが設定どおりに応答しません。バスをスキャンして探してください。</translation>
    </message>
    <message>
        <source>The servo did not answer. Check its power and cable, or scan the bus again.</source>
        <translation>サーボが応答しませんでした。電源とケーブルを確認するか、もう一度バスをスキャンしてください。</translation>
    </message>
    <message numerus="yes">
        <source>%n servo(s) found in %1 s (tried %2 baud).</source>
        <translation>
            <numerusform>%1 秒で %n 台のサーボが見つかりました（試したボーレート: %2）。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n servo(s) answered only when pinged again with a longer wait.</source>
        <translation>
            <numerusform>%n 台のサーボは、待ち時間を延ばして問い合わせ直したときにだけ応答しました。</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ballcloth::gui::BenchProfileText</name>
    <message>
        <source>Could not open the bench profile %1: %2</source>
        <translation>ベンチプロファイル %1 を開けませんでした：%2</translation>
    </message>
</context>
<context>
    <name>ballcloth::widgets::RunSummaryText</name>
    <message>
        <source>%1 °/s</source>
        <translation>%1 °/s</translation>
    </message>
    <message>
        <source>%1 °/s, on the target of %2 °/s</source>
        <translation>%1 °/s（目標の %2 °/s どおり）</translation>
    </message>
    <message>
        <source>%1 °/s, %2 % below the target of %3 °/s</source>
        <translation>%1 °/s（目標の %3 °/s より %2 % 低い）</translation>
    </message>
    <message>
        <source>%1 °/s, %2 % above the target of %3 °/s</source>
        <translation>%1 °/s（目標の %3 °/s より %2 % 高い）</translation>
    </message>
    <message>
        <source>Closed loop: C = %1 mm, f = %2 Hz, estimated spin efficiency %3</source>
        <translation>閉ループ：C = %1 mm、f = %2 Hz、推定スピン効率 %3</translation>
    </message>
    <message>
        <source>no whole cycle to adjust from</source>
        <translation>調整に使える完全な周期がまだありません</translation>
    </message>
    <message>
        <source>below the noise floor: the gyro resolves a spin from %1 °/s in a cycle (its noise %2 °/s), more than the target, so the circle was held</source>
        <translation>ノイズフロア以下：ジャイロが 1 周期で分解できるスピンは %1 °/s 以上（ノイズ %2 °/s）で、目標より大きいため、円を保持しました</translation>
    </message>
    <message>
        <source>%1 cycles not counted (ramps, within the gyro&apos;s noise or the wrong way)</source>
        <translation>%1 周期は不採用（移行中、ジャイロのノイズ内、または逆回転）</translation>
    </message>
    <message>
        <source>saturated by the finger travel or speed limit at C = %1 mm, f = %2 Hz</source>
        <translation>C = %1 mm、f = %2 Hz で指のストロークまたは速度の限界により飽和</translation>
    </message>
    <message>
        <source>on target after %1 adjustments</source>
        <translation>%1 回の調整で目標に到達</translation>
    </message>
    <message>
        <source>Orbit learning: gain %1, largest correction %2 mm after %3 cycles</source>
        <translation>軌道学習：ゲイン %1、%3 周期後の最大補正 %2 mm</translation>
    </message>
    <message>
        <source>no whole cycle to learn from</source>
        <translation>学習に使える完全な周期がまだありません</translation>
    </message>
    <message>
        <source>saturated: the correction is held at the limit of the fingers&apos; travel or speed</source>
        <translation>飽和：補正は指のストロークまたは速度の限界で保持されています</translation>
    </message>
    <message>
        <source>learning</source>
        <translation>学習中</translation>
    </message>
    <message>
        <source>Cycles: %1</source>
        <translation>周期数：%1</translation>
    </message>
    <message>
        <source>Final spin rate: %1</source>
        <translation>最終回転速度：%1</translation>
    </message>
    <message>
        <source>Final tracking error: %1 mm</source>
        <translation>最終追従誤差：%1 mm</translation>
    </message>
    <message>
        <source>Simulation truth (a model, not data): final tracking error %1 mm</source>
        <translation>シミュレーションの真値（モデルであり実測ではありません）：最終追従誤差 %1 mm</translation>
    </message>
    <message>
        <source>Simulation truth (a model, not data): final spin rate %1, final tracking error %2 mm</source>
        <translation>シミュレーションの真値（モデルであり実測ではありません）：最終回転速度 %1、最終追従誤差 %2 mm</translation>
    </message>
    <message>
        <source>learning from %1, its filter leading by %2 s; |Q(1 − L·P)| ≤ %3 on the plant the planner believes</source>
        <translation>%1 から学習、学習フィルタの進み %2 s；計画側が想定するプラントで |Q(1 − L·P)| ≤ %3</translation>
    </message>
    <message>
        <source>the gyro&apos;s estimate Xce</source>
        <translation>ジャイロの推定 Xce</translation>
    </message>
    <message>
        <source>the kinematic estimate Xck</source>
        <translation>運動学の推定 Xck</translation>
    </message>
    <message>
        <source>the fused estimate Xcf</source>
        <translation>融合推定 Xcf</translation>
    </message>
    <message>
        <source>Slip indicator: not measured (no kinematic path)</source>
        <translation>滑り指標：未計測（運動学の経路なし）</translation>
    </message>
    <message>
        <source>Slip indicator: %1 (the gyro&apos;s path over the kinematic one)</source>
        <translation>滑り指標：%1（ジャイロの経路 ÷ 運動学の経路）</translation>
    </message>
    <message>
        <source>Tracked by %1</source>
        <translation>追従の基準：%1</translation>
    </message>
</context>
<context>
    <name>ballcloth::widgets::SimulatedBenchEditor</name>
    <message>
        <source>Ideal (the planner&apos;s own model)</source>
        <translation>理想（計画側のモデルそのもの）</translation>
    </message>
    <message>
        <source>Paper (a calibrated model, not data)</source>
        <translation>論文（較正したモデル、データではない）</translation>
    </message>
    <message>
        <source>Custom</source>
        <translation>カスタム</translation>
    </message>
    <message>
        <source>The paper preset is a calibrated model: its values are tuned so that the simulation reproduces the losses the paper measured. It is not data from any bench.</source>
        <translation>論文プリセットは較正したモデルです。シミュレーションが論文で測定された損失を再現するよう値を調整したもので、どの実験台のデータでもありません。</translation>
    </message>
    <message>
        <source>Custom values: a model of a bench, not data.</source>
        <translation>カスタムの値：実験台のモデルであり、データではありません。</translation>
    </message>
    <message>
        <source>The simulated ball does what the planner&apos;s model says.</source>
        <translation>シミュレーションのボールは計画側のモデルどおりに動きます。</translation>
    </message>
    <message>
        <source>Bench model</source>
        <translation>実験台モデル</translation>
    </message>
    <message>
        <source>Spin efficiency</source>
        <translation>スピン効率</translation>
    </message>
    <message>
        <source>Roll efficiency</source>
        <translation>転がり効率</translation>
    </message>
    <message>
        <source>Bench a (mm)</source>
        <translation>実験台の a (mm)</translation>
    </message>
    <message>
        <source>Bench A (mm)</source>
        <translation>実験台の A (mm)</translation>
    </message>
    <message>
        <source>Bench R (mm)</source>
        <translation>実験台の R (mm)</translation>
    </message>
    <message>
        <source>Servo lag (s)</source>
        <translation>サーボの遅れ (s)</translation>
    </message>
    <message>
        <source>Backlash (mm)</source>
        <translation>バックラッシ (mm)</translation>
    </message>
    <message>
        <source>Gyro noise (°/s)</source>
        <translation>ジャイロのノイズ (°/s)</translation>
    </message>
    <message>
        <source>Gyro bias X (°/s)</source>
        <translation>ジャイロのバイアス X (°/s)</translation>
    </message>
    <message>
        <source>Gyro bias Y (°/s)</source>
        <translation>ジャイロのバイアス Y (°/s)</translation>
    </message>
    <message>
        <source>Gyro bias Z (°/s)</source>
        <translation>ジャイロのバイアス Z (°/s)</translation>
    </message>
    <message>
        <source>Accelerometer noise (g)</source>
        <translation>加速度計のノイズ (g)</translation>
    </message>
    <message>
        <source>White noise of the IMU&apos;s accelerometer (1 sigma per axis); it reaches the IMU&apos;s own roll and pitch through their fusion; range %1</source>
        <translation>IMU の加速度計の白色ノイズ（各軸 1σ）。センサーフュージョンを通じて IMU 自身のロールとピッチに影響します。範囲 %1</translation>
    </message>
    <message>
        <source>IMU rate (Hz)</source>
        <translation>IMU のレート (Hz)</translation>
    </message>
    <message>
        <source>planner&apos;s</source>
        <translation>計画側の値</translation>
    </message>
    <message>
        <source>Range %1</source>
        <translation>範囲 %1</translation>
    </message>
    <message>
        <source>Range %1; empty: the planner&apos;s value</source>
        <translation>範囲 %1。空欄：計画側の値</translation>
    </message>
    <message>
        <source>The ball&apos;s spin about the vertical as a fraction of what its real rolling implies; range %1</source>
        <translation>鉛直軸まわりのボールのスピンの、実際の転がりから決まるスピンに対する割合。範囲 %1</translation>
    </message>
    <message>
        <source>Micro-slip: the ball&apos;s horizontal rotation as a fraction of what the contact point&apos;s motion implies; range %1</source>
        <translation>微小すべり：水平軸まわりのボールの回転の、接触点の動きから決まる回転に対する割合。範囲 %1</translation>
    </message>
    <message>
        <source>%1: enter a value in %2.</source>
        <translation>%1：%2 の値を入力してください。</translation>
    </message>
    <message>
        <source>%1: &quot;%2&quot; is not a number.</source>
        <translation>%1：「%2」は数値ではありません。</translation>
    </message>
    <message>
        <source>%1: %2 is out of range; it must be in %3.</source>
        <translation>%1：%2 は範囲外です。%3 の値にしてください。</translation>
    </message>
    <message>
        <source>Bench a, A and R do not make a valid hand together: %1</source>
        <translation>実験台の a、A、R の組み合わせではハンドが成り立ちません：%1</translation>
    </message>
    <message>
        <source>Physics (MuJoCo, a model, not data)</source>
        <translation>物理（MuJoCo、モデルでありデータではない）</translation>
    </message>
    <message>
        <source>The physics bench is a model, not data: MuJoCo&apos;s ball on a lattice cloth, its settings measured for convergence and speed, tuned to nothing measured on a bench. Spin and roll losses emerge from the contact.</source>
        <translation>物理ベンチはモデルであり、データではありません。格子状の布に載った MuJoCo のボールで、設定は収束と速度を測って決めたものであり、ベンチで測った値には合わせていません。回転と転がりの損失は接触から生じます。</translation>
    </message>
    <message>
        <source>On a physics bench the spin and roll losses emerge from the contact: there is no efficiency to set.</source>
        <translation>物理ベンチでは回転と転がりの損失は接触から生じるため、設定する効率はありません。</translation>
    </message>
</context>
<context>
    <name>ballcloth::gui::IdentificationService</name>
    <message>
        <source>There is no identified model to save.</source>
        <translation>保存する同定モデルがありません。</translation>
    </message>
</context>
<context>
    <name>ballcloth::gui::IdentificationDialog</name>
    <message>
        <source>Identifying…</source>
        <translation>同定しています…</translation>
    </message>
    <message>
        <source>Identification</source>
        <translation>同定</translation>
    </message>
    <message>
        <source>Save identified model…</source>
        <translation>同定したモデルを保存…</translation>
    </message>
    <message>
        <source>Use identified model</source>
        <translation>同定したモデルを使う</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>閉じる</translation>
    </message>
</context>
<context>
    <name>ballcloth::gui::IdentificationText</name>
    <message>
        <source>cannot identify from it: %1</source>
        <translation>同定できません：%1</translation>
    </message>
    <message>
        <source>%1: identified</source>
        <translation>%1：同定済み</translation>
    </message>
    <message>
        <source>%1: not identified</source>
        <translation>%1：同定できず</translation>
    </message>
    <message>
        <source>%1 cannot be identified: %2</source>
        <translation>%1 は同定できません：%2</translation>
    </message>
    <message>
        <source>Identified from %1 (%2 IMU samples, %3 s)</source>
        <translation>%1 から同定（IMU サンプル %2 個、%3 秒）</translation>
    </message>
    <message>
        <source>k (effective): %1</source>
        <translation>k（実効）：%1</translation>
    </message>
    <message>
        <source>k of the planner: %1 (gain ratio %2: roll efficiency and geometry together)</source>
        <translation>計画側の k：%1（ゲイン比 %2：転がり効率と形状の両方を含む）</translation>
    </message>
    <message>
        <source>B column angles: %1°, %2°</source>
        <translation>B の列の角度：%1°、%2°</translation>
    </message>
    <message>
        <source>B: (%1, %2) (%3, %4)</source>
        <translation>B：(%1, %2) (%3, %4)</translation>
    </message>
    <message>
        <source>Spin efficiency: %1</source>
        <translation>スピン効率：%1</translation>
    </message>
    <message>
        <source>Servo lag: %1 ms</source>
        <translation>サーボの遅れ：%1 ms</translation>
    </message>
    <message>
        <source>Gyro bias: %1 °/s ± %2 (from %3 s at rest)</source>
        <translation>ジャイロのバイアス：%1 °/s ± %2（静止 %3 秒から）</translation>
    </message>
    <message>
        <source>Gyro bias: not identified, no rest of at least %1 s (taken as 0)</source>
        <translation>ジャイロのバイアス：同定できず、%1 秒以上の静止区間がありません（0 とみなします）</translation>
    </message>
    <message>
        <source>Residual: %1 mm rms</source>
        <translation>残差：二乗平均平方根 %1 mm</translation>
    </message>
    <message>
        <source>Plans with the nominal model</source>
        <translation>計画：公称モデル</translation>
    </message>
    <message>
        <source>Plans with the identified model (k %1, spin efficiency %2)</source>
        <translation>計画：同定モデル（k %1、スピン効率 %2）</translation>
    </message>
    <message>
        <source>The runs plan with the planner&apos;s geometry and its fitted map.</source>
        <translation>実行は計画側の形状とそのフィットした写像で計画します。</translation>
    </message>
    <message>
        <source>Identified from %1</source>
        <translation>%1 から同定</translation>
    </message>
</context>
<context>
    <name>ballcloth::gui::IdentificationBinding</name>
    <message>
        <source>Saved the identified model to %1</source>
        <translation>同定したモデルを %1 に保存しました</translation>
    </message>
    <message>
        <source>Could not save the identified model: %1</source>
        <translation>同定したモデルを保存できませんでした：%1</translation>
    </message>
    <message>
        <source>Identify from session</source>
        <translation>セッションから同定</translation>
    </message>
    <message>
        <source>An identification is still running.</source>
        <translation>同定はまだ実行中です。</translation>
    </message>
    <message>
        <source>Identifying %1…</source>
        <translation>%1 を同定しています…</translation>
    </message>
    <message>
        <source>Identifying %1 sessions…</source>
        <translation>%1 個のセッションを同定しています…</translation>
    </message>
    <message>
        <source>None of the sessions could be identified.</source>
        <translation>どのセッションも同定できませんでした。</translation>
    </message>
    <message>
        <source>Identified; %1 of the sessions could not be identified.</source>
        <translation>同定しました。%1 個のセッションは同定できませんでした。</translation>
    </message>
    <message>
        <source>Identified the model of %1.</source>
        <translation>%1 のモデルを同定しました。</translation>
    </message>
    <message>
        <source>Save identified model</source>
        <translation>同定したモデルを保存</translation>
    </message>
    <message>
        <source>Identified model (*.json)</source>
        <translation>同定モデル (*.json)</translation>
    </message>
</context>
<context>
    <name>ballcloth::widgets::SweepPanel</name>
    <message>
        <source>Targets: &quot;%1&quot; is not a rate above 0 deg/s.</source>
        <translation>目標: 「%1」は 0 deg/s を超える速度ではありません。</translation>
    </message>
    <message>
        <source>Targets: give at least one rate in deg/s, separated by commas.</source>
        <translation>目標: deg/s の速度をカンマ区切りで 1 つ以上入力してください。</translation>
    </message>
    <message>
        <source>Output folder: give a folder for the sweeps.</source>
        <translation>出力フォルダー: スイープの保存先フォルダーを指定してください。</translation>
    </message>
    <message>
        <source>Spin-rate sweep: contact circle radius</source>
        <translation>回転速度スイープ: 接触円の半径</translation>
    </message>
    <message>
        <source>Spin-rate sweep: spin rate reached</source>
        <translation>回転速度スイープ: 到達した回転速度</translation>
    </message>
    <message>
        <source>target spin rate (deg/s)</source>
        <translation>目標回転速度 (deg/s)</translation>
    </message>
    <message>
        <source>radius of the dead-reckoned contact point (mm)</source>
        <translation>推定した接触点の半径 (mm)</translation>
    </message>
    <message>
        <source>spin rate reached |ω#dG#u| (deg/s)</source>
        <translation>到達した回転速度 |ω#dG#u| (deg/s)</translation>
    </message>
    <message>
        <source>model (planned)</source>
        <translation>モデル (計画値)</translation>
    </message>
    <message>
        <source>open loop: mean, min-max</source>
        <translation>開ループ: 平均と最小〜最大</translation>
    </message>
    <message>
        <source>closed loop: mean, min-max</source>
        <translation>閉ループ: 平均と最小〜最大</translation>
    </message>
    <message>
        <source>simulated bench, preset paper: a calibrated model, not data</source>
        <translation>シミュレーションの実験台 (論文のプリセット): 較正したモデルであり、実測データではありません</translation>
    </message>
    <message>
        <source>simulated bench, ideal (the planner's own model, not data)</source>
        <translation>シミュレーションの実験台 (理想): 計画と同じモデルであり、実測データではありません</translation>
    </message>
    <message>
        <source>simulated bench, preset %1: a model, not data</source>
        <translation>シミュレーションの実験台 (プリセット %1): モデルであり、実測データではありません</translation>
    </message>
    <message>
        <source>%1 runs done</source>
        <translation>%1 回完了</translation>
    </message>
    <message>
        <source>%1 of %2 runs</source>
        <translation>%2 回中 %1 回</translation>
    </message>
    <message>
        <source>run %1 of %2</source>
        <translation>%2 回中 %1 回目</translation>
    </message>
    <message>
        <source>Targets (deg/s)</source>
        <translation>目標 (deg/s)</translation>
    </message>
    <message>
        <source>Spin rates to run, separated by commas; the default is the paper's 12 targets from 0.06 to 15 deg/s</source>
        <translation>実行する回転速度をカンマ区切りで入力します。既定値は論文の 0.06〜15 deg/s の 12 個の目標です</translation>
    </message>
    <message>
        <source>Repeats</source>
        <translation>繰り返し</translation>
    </message>
    <message>
        <source>f</source>
        <translation>f</translation>
    </message>
    <message>
        <source>f of the contact point's circle. A target that needs more finger travel than the hand has at this f runs at the lowest f that fits.</source>
        <translation>接触点の円の f。この f で指の可動範囲を超える目標は、収まる最小の f で実行します。</translation>
    </message>
    <message>
        <source>Cycles per run</source>
        <translation>1 回あたりの周期数</translation>
    </message>
    <message>
        <source>Closed loop</source>
        <translation>閉ループ</translation>
    </message>
    <message>
        <source>off</source>
        <translation>オフ</translation>
    </message>
    <message>
        <source>on</source>
        <translation>オン</translation>
    </message>
    <message>
        <source>both (open and closed loop)</source>
        <translation>両方 (開ループと閉ループ)</translation>
    </message>
    <message>
        <source>Simulated bench</source>
        <translation>シミュレーションの実験台</translation>
    </message>
    <message>
        <source>paper (a calibrated model)</source>
        <translation>論文 (較正したモデル)</translation>
    </message>
    <message>
        <source>ideal (the planner's model)</source>
        <translation>理想 (計画と同じモデル)</translation>
    </message>
    <message>
        <source>Output folder</source>
        <translation>出力フォルダー</translation>
    </message>
    <message>
        <source>Each sweep writes sweep.csv, the plots and its runs into a new folder here</source>
        <translation>各スイープは sweep.csv、グラフ、各実行の記録をここの新しいフォルダーに書き込みます</translation>
    </message>
    <message>
        <source>Open folder</source>
        <translation>フォルダーを開く</translation>
    </message>
    <message>
        <source>Runs ballcloth-cli sweep on the simulated bench, as fast as it computes; every run is recorded. The figures of a simulated bench come from a model, not from data.</source>
        <translation>シミュレーションの実験台で ballcloth-cli のスイープを計算できる最速で実行します。各実行は記録されます。シミュレーションの結果はモデルによるもので、実測データではありません。</translation>
    </message>
    <message>
        <source>Start sweep</source>
        <translation>スイープ開始</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>キャンセル</translation>
    </message>
    <message>
        <source>Recording into %1</source>
        <translation>%1 に記録中</translation>
    </message>
    <message>
        <source>The sweep stopped: %1 (%2 of %3 runs kept in %4)</source>
        <translation>スイープが停止しました: %1 (%3 回中 %2 回分を %4 に保存)</translation>
    </message>
    <message>
        <source>Cancelled: %1 of %2 runs kept in %3</source>
        <translation>キャンセルしました: %2 回中 %1 回分を %3 に保存</translation>
    </message>
    <message>
        <source>%1 runs in %2</source>
        <translation>%1 回分を %2 に保存</translation>
    </message>
</context>
<context>
    <name>ballcloth::gui::SweepService</name>
    <message>
        <source>The sweep needs ballcloth-cli, which is not at %1.</source>
        <translation>スイープには ballcloth-cli が必要ですが、%1 にありません。</translation>
    </message>
    <message>
        <source>Output folder: cannot write into %1.</source>
        <translation>出力フォルダー: %1 に書き込めません。</translation>
    </message>
    <message>
        <source>ballcloth-cli did not start: %1</source>
        <translation>ballcloth-cli を起動できませんでした: %1</translation>
    </message>
    <message>
        <source>ballcloth-cli ended with status %1</source>
        <translation>ballcloth-cli が終了コード %1 で終了しました</translation>
    </message>
</context>
<context>
    <name>ballcloth::gui::HandBinding</name>
    <message>
        <source>Could not connect: %1</source>
        <translation>接続できませんでした：%1</translation>
    </message>
    <message>
        <source>Running</source>
        <translation>実行中</translation>
    </message>
    <message>
        <source>Running, recording to %1</source>
        <translation>実行中、%1 に記録しています</translation>
    </message>
    <message>
        <source>Run failed: %1</source>
        <translation>実行に失敗しました：%1</translation>
    </message>
    <message>
        <source>Run finished; recorded in %1</source>
        <translation>実行が終了しました。%1 に記録しました</translation>
    </message>
    <message>
        <source>Connected: %1</source>
        <translation>接続中：%1</translation>
    </message>
    <message>
        <source>Choose Spin or Orbit to start a run; Manual follows the sliders.</source>
        <translation>実行を開始するには「回転」か「軌道」を選んでください。「手動」はスライダーに従います。</translation>
    </message>
    <message>
        <source>Starting as soon as the hand and the fit are ready…</source>
        <translation>ハンドとフィットの準備ができしだい開始します…</translation>
    </message>
</context>
<context>
    <name>ballcloth::gui::ProfileController</name>
    <message>
        <source>Bench profile: %1</source>
        <translation>ベンチプロファイル：%1</translation>
    </message>
</context>
<context>
    <name>ballcloth::widgets::PhysicsSettingsFields</name>
    <message>
        <source>%1: enter a value in %2.</source>
        <translation>%1：%2 の値を入力してください。</translation>
    </message>
    <message>
        <source>%1: &quot;%2&quot; is not a number.</source>
        <translation>%1：「%2」は数値ではありません。</translation>
    </message>
    <message>
        <source>%1: %2 is out of range; it must be in %3.</source>
        <translation>%1：%2 は範囲外です。%3 の値にしてください。</translation>
    </message>
    <message>
        <source>Lattice divisions</source>
        <translation>格子の分割数</translation>
    </message>
    <message>
        <source>Member shells</source>
        <translation>部材の層数</translation>
    </message>
    <message>
        <source>Timestep (s)</source>
        <translation>時間刻み (s)</translation>
    </message>
    <message>
        <source>Solver iterations</source>
        <translation>ソルバーの反復回数</translation>
    </message>
    <message>
        <source>Solver tolerance</source>
        <translation>ソルバーの許容誤差</translation>
    </message>
    <message>
        <source>Sliding friction</source>
        <translation>滑り摩擦係数</translation>
    </message>
    <message>
        <source>Torsional friction (mm)</source>
        <translation>ねじり摩擦 (mm)</translation>
    </message>
    <message>
        <source>Cloth mass (kg)</source>
        <translation>布の質量 (kg)</translation>
    </message>
    <message>
        <source>Node damping (N s/m)</source>
        <translation>節点の減衰 (N s/m)</translation>
    </message>
    <message>
        <source>Node armature (kg)</source>
        <translation>節点のアーマチュア (kg)</translation>
    </message>
    <message>
        <source>Constraint time constant (s)</source>
        <translation>拘束の時定数 (s)</translation>
    </message>
    <message>
        <source>Constraint impedance</source>
        <translation>拘束のインピーダンス</translation>
    </message>
    <message>
        <source>Ball inertia factor</source>
        <translation>ボールの慣性係数</translation>
    </message>
    <message>
        <source>Settle damping (1/s)</source>
        <translation>静止時の減衰 (1/s)</translation>
    </message>
    <message>
        <source>Physics bench (MuJoCo)</source>
        <translation>物理ベンチ（MuJoCo）</translation>
    </message>
    <message>
        <source>Range %1</source>
        <translation>範囲 %1</translation>
    </message>
</context>
<context>
    <name>ballcloth::widgets::PhysicsFitBox</name>
    <message>
        <source>%v of %m inputs settled</source>
        <translation>%m 入力中 %v 静止</translation>
    </message>
    <message>
        <source>No physics fit yet.</source>
        <translation>物理ベンチのフィットはまだありません。</translation>
    </message>
    <message>
        <source>Settling the physics ball at each grid input…</source>
        <translation>グリッドの各入力で物理ベンチのボールを静止させています…</translation>
    </message>
    <message>
        <source>Physics fit failed: %1</source>
        <translation>物理ベンチのフィットに失敗しました：%1</translation>
    </message>
    <message>
        <source>Connect the simulated hand with the physics bench to fit on it.</source>
        <translation>物理ベンチでフィットするには、物理ベンチのシミュレーションハンドを接続してください。</translation>
    </message>
    <message>
        <source>Linear map on the physics bench</source>
        <translation>物理ベンチの線形写像</translation>
    </message>
    <message>
        <source>k and B fitted to where the physics ball comes to rest: a model, not data. The planner keeps the model&apos;s map.</source>
        <translation>物理ベンチのボールが静止する位置に合わせた k と B です。モデルであり、データではありません。計画にはモデルの写像を使い続けます。</translation>
    </message>
    <message>
        <source>Coarse grid (%1 inputs)</source>
        <translation>粗いグリッド（%1 入力）</translation>
    </message>
    <message>
        <source>Bench grid (%1 inputs)</source>
        <translation>ベンチのグリッド（%1 入力）</translation>
    </message>
    <message>
        <source>Fit on the physics bench</source>
        <translation>物理ベンチでフィット</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>キャンセル</translation>
    </message>
</context>
</TS>
