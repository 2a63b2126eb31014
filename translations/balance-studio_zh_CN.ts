<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN" sourcelanguage="en">
<context>
    <name>CommandLine</name>
    <message>
        <location filename="../app/src/cli_parser.cpp" line="+29"/>
        <source>%1: %2 (see --help)</source>
        <translation>%1：%2（参见 --help）</translation>
    </message>
    <message>
        <location filename="../app/src/cli_actions.cpp" line="+70"/>
        <source>--total-time applies to the fixed and equal policies only, but the policy is %1</source>
        <translation>--total-time 仅适用于 fixed 和 equal 策略，但当前策略为 %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>--find-shortest-time searches the total time of the fixed policy, but the policy is %1; add --policy fixed</source>
        <translation>--find-shortest-time 搜索的是 fixed 策略的总时长，但当前策略为 %1；请加上 --policy fixed</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>--policy %1 needs --total-time SECONDS: %2 gives no total time</source>
        <translation>--policy %1 需要 --total-time SECONDS：%2 未给出总时长</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>warning: %1</source>
        <translation>警告：%1</translation>
    </message>
    <message>
        <location line="+13"/>
        <location line="+36"/>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <location filename="../app/src/cli_summary.cpp" line="+278"/>
        <source>Project</source>
        <translation>项目</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>File</source>
        <translation>文件</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Via points</source>
        <translation>途经点</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+4"/>
        <source>Policy</source>
        <translation>时间策略</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Virtual knots</source>
        <translation>虚拟节点</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Total time</source>
        <translation>总时长</translation>
    </message>
    <message>
        <location line="-177"/>
        <location line="+32"/>
        <location line="+18"/>
        <location line="+127"/>
        <location line="+75"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message numerus="yes">
        <location line="-218"/>
        <source>%n via points from %1 s to %2 s</source>
        <translation>
            <numerusform>%n 个途经点，%1 s 至 %2 s</numerusform>
        </translation>
    </message>
    <message>
        <location line="+7"/>
        <source>via point %1 from %2 s to %3 s</source>
        <translation>途经点 %1，%2 s 至 %3 s</translation>
    </message>
    <message numerus="yes">
        <location line="+129"/>
        <source>a session of %n segments, each timed by its own policy</source>
        <translation>
            <numerusform>由 %n 个段组成的训练课程，各段按各自的时间策略计时</numerusform>
        </translation>
    </message>
    <message>
        <location line="+9"/>
        <source>T_min</source>
        <translation>T_min</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 s (cylinder %2)</source>
        <translation>%1 s（电动缸 %2）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Shortest feasible time</source>
        <translation>最短可行时长</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Intervals</source>
        <translation>时间间隔</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Arrival times</source>
        <translation>到达时刻</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Holds</source>
        <translation>停留</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1. %2: %3 s to %4 s</source>
        <translation>%1. %2：%3 s 至 %4 s</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>, lead-in from %1 s</source>
        <translation>，过渡自 %1 s 开始</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>, fitted to %1 % of its amplitude</source>
        <translation>，已适配为其幅值的 %1 %</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>, %1</source>
        <translation>，%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Segments</source>
        <translation>段</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Limit use</source>
        <translation>限值使用</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>planned against %1 % of the velocity and acceleration limits</source>
        <translation>按速度和加速度限值的 %1 % 规划</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Jerk</source>
        <translation>加加速度</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 mm^2/s^5</source>
        <translation>%1 mm^2/s^5</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Baseline jerk</source>
        <translation>基准加加速度</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 mm^2/s^5 (equal intervals, within the limits)</source>
        <translation>%1 mm^2/s^5（等间隔，在限值内）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 mm^2/s^5 (equal intervals, outside the limits)</source>
        <translation>%1 mm^2/s^5（等间隔，超出限值）</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Jerk / baseline</source>
        <translation>加加速度 / 基准</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 (above the baseline: the min_speed interval caps bind, eq. 21)</source>
        <translation>%1（高于基准：min_speed 策略的区间上限起作用，式 (21)）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 (above the baseline: the pins and interval bounds bind; the baseline keeps none)</source>
        <translation>%1（高于基准：固定到达时刻和间隔界限起作用；基准不含这些约束）</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Result</source>
        <translation>结果</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>feasible</source>
        <translation>可行</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>infeasible</source>
        <translation>超出限值</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reason</source>
        <translation>原因</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Unmet pins</source>
        <translation>无法满足的固定到达时刻</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Smallest feasible total time</source>
        <translation>最小可行总时长</translation>
    </message>
    <message>
        <location line="-192"/>
        <location line="+195"/>
        <source>not found</source>
        <translation>未找到</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Algorithm</source>
        <translation>算法</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Evaluations</source>
        <translation>评估次数</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Solve time</source>
        <translation>求解耗时</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message>
        <location line="-246"/>
        <location line="+251"/>
        <source>Cylinder</source>
        <translation>电动缸</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>max |v| [mm/s]</source>
        <translation>最大 |v| [mm/s]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>limit [mm/s]</source>
        <translation>上限 [mm/s]</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+4"/>
        <source>of limit</source>
        <translation>占上限</translation>
    </message>
    <message>
        <location line="-2"/>
        <location line="+4"/>
        <source>of margin</source>
        <translation>占裕量限值</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>max |a| [mm/s^2]</source>
        <translation>最大 |a| [mm/s^2]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>limit [mm/s^2]</source>
        <translation>上限 [mm/s^2]</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <location line="-284"/>
        <source>%1 (time weight %2 1/s, jerk weight %3 s^5/mm^2)</source>
        <translation>%1（时间权重 %2 1/s，加加速度权重 %3 s^5/mm^2）</translation>
    </message>
    <message numerus="yes">
        <location line="+15"/>
        <source>%n intervals from %1 s to %2 s</source>
        <translation>
            <numerusform>%n 个间隔，%1 s 至 %2 s</numerusform>
        </translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Time [s]</source>
        <translation>时间 [s]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Quantity</source>
        <translation>物理量</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Value</source>
        <translation>数值</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Limit</source>
        <translation>限值</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Violations</source>
        <translation>超限项</translation>
    </message>
    <message numerus="yes">
        <location line="+2"/>
        <source>... and %n more</source>
        <translation>
            <numerusform>……另有 %n 项</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../app/src/cli_actions.cpp" line="-103"/>
        <source>--policy, --total-time and --find-shortest-time apply to a single script, but %1 is a session of %n segments, each timed by its own policy</source>
        <translation>
            <numerusform>--policy、--total-time 和 --find-shortest-time 只适用于单个脚本，而 %1 是由 %n 个段组成的训练课程，各段按各自的时间策略计时</numerusform>
        </translation>
    </message>
    <message>
        <location line="+99"/>
        <source>%1: nothing written: %2</source>
        <translation>%1：未写入任何内容：%2</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>motion file</source>
        <translation>运动文件</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>CSV</source>
        <translation>CSV 文件</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>glTF scene with the platform animation</source>
        <translation>带平台动画的 glTF 场景</translation>
    </message>
    <message numerus="yes">
        <location line="+27"/>
        <source>Wrote the %1 %2: %n samples at %3 Hz over %4 s</source>
        <translation>
            <numerusform>已写入%1 %2：%n 个样本，采样率 %3 Hz，时长 %4 s</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+5"/>
        <source>, scene %1 (platform node &quot;%2&quot;, %n cues)</source>
        <translation>
            <numerusform>，场景 %1（平台节点 &quot;%2&quot;，%n 个提示）</numerusform>
        </translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Wrote the report %1: position, velocity, acceleration and jerk of the six cylinders over %2 s</source>
        <translation>已写入报告 %1：六个电动缸在 %2 s 内的位置、速度、加速度和加加速度</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1: the plan is infeasible, the report marks it: %2</source>
        <translation>%1：规划不可行，报告已标出：%2</translation>
    </message>
    <message numerus="yes">
        <location line="+98"/>
        <source>Wrote the project %1 from the recording %2: %n via points, one every %3 s, pinned, over %4 s</source>
        <translation>
            <numerusform>已由记录 %2 写入项目 %1：%n 个途经点，每 %3 s 一个，均已固定，共 %4 s</numerusform>
        </translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Clamped: none, every via point is within the stroke</source>
        <translation>限幅：无，所有途经点都在行程内</translation>
    </message>
    <message numerus="yes">
        <location line="+5"/>
        <source>Clamped into the stroke: %n via points (%1)</source>
        <translation>
            <numerusform>已限幅到行程内：%n 个途经点（%1）</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+5"/>
        <source>Gaps bridged by the reader: %n</source>
        <translation>
            <numerusform>读取时补齐的缺口：%n</numerusform>
        </translation>
    </message>
    <message>
        <location line="+70"/>
        <source>%1: %2 s to %3 s, %4 samples at %5 Hz after preparation</source>
        <translation>%1：%2 s 至 %3 s，预处理后共 %4 个样本，采样率 %5 Hz</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Balance assessment of %1</source>
        <translation>%1 的平衡评估</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Compared with %1</source>
        <translation>对比 %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1, %2 s to %3 s</source>
        <translation>%1，%2 s 至 %3 s</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Wrote the report %1</source>
        <translation>已写出报告 %1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1: the window needs a display, and none is set (DISPLAY, WAYLAND_DISPLAY); without one use --plan, --export or --screenshot (see --help)</source>
        <translation>%1：窗口需要显示器，但未设置（DISPLAY、WAYLAND_DISPLAY）；没有显示器时请使用 --plan、--export 或 --screenshot（参见 --help）</translation>
    </message>
    <message>
        <location filename="../app/src/cli_summary.cpp" line="+302"/>
        <source>%1: passed: %2 file, %3 samples at %4 Hz over %5 s</source>
        <translation>%1：校验通过：%2 文件，%3 个样本，采样率 %4 Hz，时长 %5 s</translation>
    </message>
    <message>
        <location filename="../app/src/cli_actions.cpp" line="-259"/>
        <location filename="../app/src/cli_summary.cpp" line="+5"/>
        <source>, checksum %1</source>
        <translation>，校验和 %1</translation>
    </message>
    <message>
        <location filename="../app/src/cli_summary.cpp" line="+2"/>
        <source>, scene %1 matches</source>
        <translation>，场景 %1 一致</translation>
    </message>
    <message>
        <location filename="../app/src/cli_parser.cpp" line="+14"/>
        <source>Plan PROJECT without a window and print a summary.</source>
        <translation>不打开窗口，规划 PROJECT 并打印摘要。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>With --plan, --export or --report: use the time policy KIND (fixed, weighted, min_speed or equal) instead of the project&apos;s.</source>
        <translation>与 --plan、--export 或 --report 一起使用：使用时间策略 KIND（fixed、weighted、min_speed 或 equal），而不是项目中的时间策略。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>KIND</source>
        <translation>KIND</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>With --plan, --export or --report: the total time in seconds for the fixed and equal policies, instead of the project&apos;s.</source>
        <translation>与 --plan、--export 或 --report 一起使用：fixed 和 equal 策略的总时长（秒），而不是项目中的总时长。</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+53"/>
        <location line="+16"/>
        <location line="+39"/>
        <location line="+5"/>
        <source>SECONDS</source>
        <translation>SECONDS</translation>
    </message>
    <message>
        <location line="-110"/>
        <source>With --plan and the fixed policy: also search the smallest total time with a feasible plan (keeping the pins and holds).</source>
        <translation>与 --plan 及 fixed 策略一起使用：同时搜索存在可行规划的最小总时长（保留固定到达时刻和停留）。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Plan --project PROJECT without a window or a display and write the motion to OUT.</source>
        <translation>不打开窗口、无需显示器，规划 --project PROJECT 并将运动写入 OUT。</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+33"/>
        <source>OUT</source>
        <translation>OUT</translation>
    </message>
    <message>
        <location line="-31"/>
        <source>With --export or --report: the project file to plan.</source>
        <translation>与 --export 或 --report 一起使用：要规划的项目文件。</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+50"/>
        <source>PROJECT</source>
        <translation>PROJECT</translation>
    </message>
    <message>
        <location line="-43"/>
        <source>HZ</source>
        <translation>HZ</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>FORMAT</source>
        <translation>FORMAT</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>With --export: use the scene FILE instead of the project&apos;s (same node names).</source>
        <translation>与 --export 一起使用：使用场景文件 FILE，而不是项目中的场景（节点名称须相同）。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>FILE</source>
        <translation>FILE</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Check the motion file MOTION (JSON, CSV or glTF) without trusting its writer; exit 0 when it passes, 1 with the first violation.</source>
        <translation>独立校验运动文件 MOTION（JSON、CSV 或 glTF），不信任其写入程序；通过时退出码为 0，否则为 1 并给出第一处违规。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>MOTION</source>
        <translation>MOTION</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Plan --project PROJECT and render the four charts (position, velocity, acceleration, jerk per cylinder) to OUT.png or OUT.pdf.</source>
        <translation>规划 --project PROJECT，并将四幅图表（每个电动缸的位置、速度、加速度、加加速度）渲染到 OUT.png 或 OUT.pdf。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Open the window on PROJECT without a display, plan it, write the window to OUT.png and exit.</source>
        <translation>在无显示器的情况下打开 PROJECT 的窗口，完成规划，将窗口写入 OUT.png 后退出。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>OUT.png</source>
        <translation>OUT.png</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>With --screenshot: put the time cursor SECONDS into the motion (0 or more) before the window is written.</source>
        <translation>与 --screenshot 一起使用：在写出窗口之前，把时间光标放在运动开始后 SECONDS 秒处（0 或更大）。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Read the recording REC (joints and trunk tilt over time) and write a project to --out: the centre of gravity&apos;s displacement and the tilt, every --interval seconds, as pinned via points.</source>
        <translation>读取记录 REC（各关节位置和躯干倾斜随时间的变化），并将项目写入 --out：每隔 --interval 秒取重心的位移和倾斜，作为固定到达时间的途经点。</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+39"/>
        <source>REC</source>
        <translation>REC</translation>
    </message>
    <message>
        <location line="-37"/>
        <source>With --import-recording: the project file to write.</source>
        <translation>与 --import-recording 一起使用：要写入的项目文件。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>With --import-recording: the seconds between via points, %1 to %2 (default 1, the paper&apos;s).</source>
        <translation>与 --import-recording 一起使用：途经点之间的秒数，%1 至 %2（默认 1，即论文的取值）。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>With --import-recording: where the thigh&apos;s and the calf&apos;s centres of gravity lie between their joints: paper (0.39 and 0.42, the default) or de-leva (0.4095 and 0.4459).</source>
        <translation>与 --import-recording 一起使用：大腿和小腿重心在其两端关节之间的位置：paper（0.39 和 0.42，默认）或 de-leva（0.4095 和 0.4459）。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>TABLE</source>
        <translation>TABLE</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>With --import-recording: times the centre of gravity&apos;s displacement, 0 to %1 (default 1).</source>
        <translation>与 --import-recording 一起使用：重心位移的倍数，0 至 %1（默认 1）。</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+5"/>
        <source>G</source>
        <translation>G</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>With --import-recording: times the trunk tilt, 0 to %1 (default 1).</source>
        <translation>与 --import-recording 一起使用：躯干倾斜的倍数，0 至 %1（默认 1）。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>With --import-recording: the platform preset the project is for (default g-balance).</source>
        <translation>与 --import-recording 一起使用：项目所用的平台预设（默认 g-balance）。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>NAME</source>
        <translation>NAME</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Assess the balance in the recording REC: the sway measures of the centre of gravity (path length, velocity, RMS, range, 95 % ellipse and ellipsoid, mean and median frequency), for the whole range and per phase between its events.</source>
        <translation>评估记录 REC 中的平衡：重心的摆动指标（路径长度、速度、均方根、范围、95 % 椭圆和椭球、平均和中位频率），针对整个范围以及事件之间的各个阶段。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>With --assess: also assess REC2 and show the two side by side (say, before and after training).</source>
        <translation>与 --assess 一起使用：同时评估 REC2，并将两者并列显示（例如训练前后）。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>REC2</source>
        <translation>REC2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>With --assess: start the range at SECONDS of the recording&apos;s time (default its start).</source>
        <translation>与 --assess 一起使用：范围从记录时间的 SECONDS 秒开始（默认为记录开头）。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>With --assess: end the range at SECONDS of the recording&apos;s time (default its end).</source>
        <translation>与 --assess 一起使用：范围在记录时间的 SECONDS 秒结束（默认为记录结尾）。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>A project file (.json). With no option, the window opens on it.</source>
        <translation>项目文件（.json）。不带选项时，窗口会打开该文件。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>[PROJECT]</source>
        <translation>[PROJECT]</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>--%1 needs %2 right after it, got the option %3</source>
        <translation>--%1 后面必须紧跟 %2，但给出的是选项 %3</translation>
    </message>
    <message numerus="yes">
        <location line="+8"/>
        <source>--%1 is given %n times (%2); give it once</source>
        <translation>
            <numerusform>--%1 给出了 %n 次（%2）；请只给一次</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+7"/>
        <source>one PROJECT file expected, got %n: %1</source>
        <translation>
            <numerusform>应为一个 PROJECT 文件，实际为 %n 个：%1</numerusform>
        </translation>
    </message>
    <message>
        <location line="+223"/>
        <source>--total-time: expected a number of seconds above 0 and at most %1, got &quot;%2&quot;</source>
        <translation>--total-time：应为大于 0 且不超过 %1 的秒数，实际为 &quot;%2&quot;</translation>
    </message>
    <message>
        <location line="-377"/>
        <source>With --export: the sample rate in Hz, %1 to %2 (default %3).</source>
        <translation>与 --export 一起使用：采样率，单位 Hz，%1 到 %2（默认 %3）。</translation>
    </message>
    <message>
        <location line="-39"/>
        <source>Balance Studio plans optimal-jerk motions for the six cylinders of the G-Balance training platform.

Exit status: 0 a feasible plan (a written export, a motion file that passes --verify, a written import), 1 bad input (or a motion file that fails --verify), 2 bad usage, 3 no feasible plan.</source>
        <translation>Balance Studio 为 G-Balance 训练平台的六个电动缸规划加加速度最优的运动。

退出状态：0 规划可行（导出已写入，运动文件通过 --verify，或导入已写入），1 输入有误（或运动文件未通过 --verify），2 用法错误，3 无可行规划。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>With --plan, --verify or --import-recording: print one JSON object instead of the summary.</source>
        <translation>与 --plan、--verify 或 --import-recording 一起使用：输出一个 JSON 对象，而不是摘要。</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>With --export: motion (the JSON motion file), csv (time and six lengths) or gltf (the scene with the platform&apos;s animation: binary for OUT.glb, text for OUT.gltf); default from OUT&apos;s extension, else motion.</source>
        <translation>与 --export 一起使用：motion（JSON 运动文件）、csv（时间和六个长度）或 gltf（带平台动画的场景：OUT.glb 为二进制，OUT.gltf 为文本）；默认由 OUT 的扩展名决定，否则为 motion。</translation>
    </message>
    <message>
        <location line="+155"/>
        <source>--screenshot OUT.png takes at most --at SECONDS and a PROJECT, and no other option</source>
        <translation>--screenshot OUT.png 最多接受 --at SECONDS 和一个 PROJECT，且不能带其他选项</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>--screenshot needs an output file</source>
        <translation>--screenshot 需要一个输出文件</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>--at: expected a time in seconds, 0 or more, got &quot;%1&quot;</source>
        <translation>--at：应为以秒计的时间（0 或更大），实际为 &quot;%1&quot;</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>%1 cannot be combined</source>
        <translation>%1 不能同时使用</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>--%1 needs %2</source>
        <translation>--%1 需要 %2</translation>
    </message>
    <message>
        <location line="+48"/>
        <source>--assess needs a recording file</source>
        <translation>--assess 需要一个记录文件</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>--assess takes a recording and no PROJECT, got %1</source>
        <translation>--assess 只接受一个记录文件，不接受 PROJECT，却得到 %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>--compare needs a recording file</source>
        <translation>--compare 需要一个记录文件</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>--%1: expected a time in seconds, got &quot;%2&quot;</source>
        <translation>--%1：应为以秒计的时间，却得到“%2”</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>--to %1 must be after --from %2</source>
        <translation>--to %1 必须晚于 --from %2</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>--assess --report: OUT must end with .pdf, got &quot;%1&quot;</source>
        <translation>--assess --report：OUT 必须以 .pdf 结尾，却得到“%1”</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>--import-recording needs a recording file</source>
        <translation>--import-recording 需要一个记录文件</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>--import-recording writes the project given with --out and takes no PROJECT, got %1</source>
        <translation>--import-recording 将项目写入 --out 指定的文件，不接受 PROJECT，但给出了 %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>--out needs a file name</source>
        <translation>--out 需要一个文件名</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>--out %1 is the recording itself; give another file for the project</source>
        <translation>--out %1 就是记录文件本身；请为项目指定另一个文件</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>--interval: expected seconds from %1 to %2, got &quot;%3&quot;</source>
        <translation>--interval：应为 %1 至 %2 的秒数，实际为 &quot;%3&quot;</translation>
    </message>
    <message>
        <location line="-68"/>
        <source>--segment-table: unknown table &quot;%1&quot;, expected paper or de-leva</source>
        <translation>--segment-table：未知的表 &quot;%1&quot;，应为 paper 或 de-leva</translation>
    </message>
    <message>
        <location line="+82"/>
        <source>--%1: expected a gain from 0 to %2, got &quot;%3&quot;</source>
        <translation>--%1：应为 0 至 %2 的增益，实际为 &quot;%3&quot;</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>--preset: unknown preset &quot;%1&quot;, expected %2</source>
        <translation>--preset：未知的预设 &quot;%1&quot;，应为 %2</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>--verify takes no PROJECT, got %1</source>
        <translation>--verify 不接受 PROJECT，实际给出了 %1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>give the project once, with --project</source>
        <translation>请只用 --project 给出一次项目</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>--%1 needs an output file</source>
        <translation>--%1 需要输出文件</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>--plan needs a PROJECT file</source>
        <translation>--plan 需要 PROJECT 文件</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>--policy: unknown policy &quot;%1&quot;, expected fixed, weighted, min_speed or equal</source>
        <translation>--policy：未知策略 &quot;%1&quot;，应为 fixed、weighted、min_speed 或 equal</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>--report: OUT must end with .png or .pdf, got &quot;%1&quot;</source>
        <translation>--report：OUT 必须以 .png 或 .pdf 结尾，实际为 &quot;%1&quot;</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>--rate: expected a sample rate from %1 to %2 Hz, got &quot;%3&quot;</source>
        <translation>--rate：采样率应为 %1 至 %2 Hz，实际为 &quot;%3&quot;</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>--format: unknown format &quot;%1&quot;, expected motion, csv or gltf</source>
        <translation>--format：未知格式 &quot;%1&quot;，应为 motion、csv 或 gltf</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>--format gltf: OUT must end with .glb (binary glTF) or .gltf (text glTF), got &quot;%1&quot;</source>
        <translation>--format gltf：OUT 必须以 .glb（二进制 glTF）或 .gltf（文本 glTF）结尾，实际为 &quot;%1&quot;</translation>
    </message>
    <message>
        <location filename="../app/src/window.cpp" line="+79"/>
        <source>%1: the plan did not finish within %2 s; no screenshot was written</source>
        <translation>%1：规划未在 %2 s 内完成；未写入截图</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>%1: --at %2: there is no planned motion to put the cursor on; no screenshot was written</source>
        <translation>%1：--at %2：没有可放置光标的已规划运动；未写入截图</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1: --at %2: the motion ends at %3 s; no screenshot was written</source>
        <translation>%1：--at %2：运动在 %3 秒结束；未写入截图</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>%1: %2: cannot write the image</source>
        <translation>%1：%2：无法写入图像</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1: window written with the plan: %2</source>
        <translation>%1：已写入带规划的窗口：%2</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>Open project</source>
        <translation>打开项目</translation>
    </message>
</context>
<context>
    <name>Report</name>
    <message>
        <location filename="../app/src/report.cpp" line="+101"/>
        <source>time [s]</source>
        <translation>时间 [s]</translation>
    </message>
    <message>
        <location line="+67"/>
        <source>Position [mm]</source>
        <translation>位置 [mm]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Velocity [mm/s]</source>
        <translation>速度 [mm/s]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Acceleration [mm/s²]</source>
        <translation>加速度上限 [mm/s²]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Jerk [mm/s³]</source>
        <translation>加加速度 [mm/s³]</translation>
    </message>
    <message>
        <location line="+52"/>
        <source>%1: %2 policy, total time %3 s, jerk %4 mm²/s⁵ (equal intervals %5)</source>
        <translation>%1：%2 策略，总时长 %3 s，加加速度 %4 mm²/s⁵（等间隔 %5）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Untitled project</source>
        <translation>未命名项目</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>cylinder %1</source>
        <translation>电动缸 %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>limits</source>
        <translation>限值</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>via points</source>
        <translation>途经点</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>limit broken</source>
        <translation>超出限值</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>INFEASIBLE: %1 The shaded stretches break a limit.</source>
        <translation>不可行：%1阴影区段超出限值。</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>%1: cannot render the PDF</source>
        <translation>%1：无法渲染 PDF</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>%1: cannot encode the PNG</source>
        <translation>%1：无法编码 PNG</translation>
    </message>
</context>
<context>
    <name>bs::Assessment</name>
    <message>
        <location filename="../model/src/assessment.cpp" line="+113"/>
        <source>%1: the recording has no samples to assess</source>
        <translation>%1：该记录没有可评估的样本</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>the segment fractions must lie between 0 and 1, got %1 (thigh) and %2 (calf)</source>
        <translation>节段比例必须介于 0 和 1 之间，却得到 %1（大腿）和 %2（小腿）</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>the limb weights must be 0 or more with a positive sum</source>
        <translation>肢体权重必须不小于 0 且总和为正</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1: the start of the range, %2 s, is not within the recording (%3 s to %4 s)</source>
        <translation>%1：范围起点 %2 s 不在记录之内（%3 s 至 %4 s）</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>%1: the end of the range, %2 s, is not within the recording (%3 s to %4 s)</source>
        <translation>%1：范围终点 %2 s 不在记录之内（%3 s 至 %4 s）</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>%1: the end of the range, %2 s, is not after its start, %3 s</source>
        <translation>%1：范围终点 %2 s 不晚于其起点 %3 s</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1: the range %2 s to %3 s is shorter than the %4 s a measure needs</source>
        <translation>%1：范围 %2 s 至 %3 s 短于测量所需的 %4 s</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>%1: the recording cannot be assessed: %2</source>
        <translation>%1：无法评估该记录：%2</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Whole range</source>
        <translation>整个范围</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Before %1</source>
        <translation>%1 之前</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>After %1</source>
        <translation>%1 之后</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 to %2</source>
        <translation>%1 至 %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 (%2 s to %3 s) is shorter than %4 s and is not measured</source>
        <translation>%1（%2 s 至 %3 s）短于 %4 s，未作测量</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Lines %1 to %2: %3 frames bridged from %4 s to %5 s (%6)</source>
        <translation>第 %1 至 %2 行：从 %4 s 到 %5 s 补插了 %3 帧（%6）</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Path length (3D)</source>
        <translation>路径长度（三维）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Path length (horizontal)</source>
        <translation>路径长度（水平）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mean velocity (3D)</source>
        <translation>平均速度（三维）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Mean velocity (horizontal)</source>
        <translation>平均速度（水平）</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>RMS distance, %1</source>
        <translation>均方根距离，%1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Range, %1</source>
        <translation>范围，%1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>95 % confidence ellipse area</source>
        <translation>95 % 置信椭圆面积</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>95 % confidence ellipsoid volume</source>
        <translation>95 % 置信椭球体积</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Mean power frequency</source>
        <translation>平均功率频率</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Median power frequency</source>
        <translation>中位功率频率</translation>
    </message>
</context>
<context>
    <name>bs::AssessmentReport</name>
    <message>
        <location filename="../widgets/src/assessment_report.cpp" line="+116"/>
        <source>Horizontal path, seen from above</source>
        <translation>水平路径（俯视）</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>to the right [mm]</source>
        <translation>向右 [mm]</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>forward [mm]</source>
        <translation>向前 [mm]</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>3D path, oblique view</source>
        <translation>三维路径（斜视）</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>Measure</source>
        <translation>指标</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Change</source>
        <translation>变化</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>%1 s to %2 s (%3 s)</source>
        <translation>%1 s 至 %2 s（%3 s）</translation>
    </message>
    <message>
        <location line="+16"/>
        <location line="+18"/>
        <source>Balance assessment</source>
        <translation>平衡评估</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Recording: %1, %2</source>
        <translation>记录：%1，%2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Compared with: %1, %2</source>
        <translation>对比：%1，%2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Centre of gravity from eq. (24)-(25) with the segment fractions %1 (thigh) and %2 (calf); resampled at %3 Hz, Butterworth low-pass of order %4 at %5 Hz run forwards and backwards, centred. Axes: x forward, y left, z up.</source>
        <translation>重心按式 (24)-(25) 计算，节段比例为 %1（大腿）和 %2（小腿）；以 %3 Hz 重采样，经 %4 阶、截止 %5 Hz 的巴特沃斯低通滤波正反向各一次，并去均值。坐标轴：x 向前，y 向左，z 向上。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Created %1 by Balance Studio.</source>
        <translation>由 Balance Studio 于 %1 生成。</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>%1 (%2 s to %3 s)</source>
        <translation>%1（%2 s 至 %3 s）</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Notes:</source>
        <translation>说明：</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1: the report could not be drawn</source>
        <translation>%1：无法绘制报告</translation>
    </message>
</context>
<context>
    <name>bs::CellValue</name>
    <message>
        <location filename="../model/src/cell_value.cpp" line="+25"/>
        <source>above %1 and at most %2 %3</source>
        <translation>大于 %1 且不超过 %2 %3</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>from %1 to %2 %3</source>
        <translation>从 %1 到 %2 %3</translation>
    </message>
    <message>
        <location line="+60"/>
        <source>%1 %2 is outside the allowed range, %3.</source>
        <translation>%1 %2 超出允许范围，应为%3。</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>“%1” is not a number. Type a number %2, with “.” as the decimal separator.</source>
        <translation>“%1”不是数字。请输入%2的数字，用“.”作小数点。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>“%1” is not a number. Type a number %2, with “%3” or “.” as the decimal separator.</source>
        <translation>“%1”不是数字。请输入%2的数字，用“%3”或“.”作小数点。</translation>
    </message>
</context>
<context>
    <name>bs::DelimitedText</name>
    <message>
        <location filename="../model/src/delimited_text.cpp" line="+42"/>
        <source>%1: line %2 is longer than %3 characters</source>
        <translation>%1：第 %2 行超过 %3 个字符</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1: line %2 cannot be read (%3)</source>
        <translation>%1：第 %2 行无法读取（%3）</translation>
    </message>
</context>
<context>
    <name>bs::Document</name>
    <message>
        <location filename="../model/src/document.cpp" line="+107"/>
        <source>this session has no script here: select a via-points segment first</source>
        <translation>此会话在此处没有脚本：请先选择一个途经点片段</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>Untitled</source>
        <translation>未命名</translation>
    </message>
    <message>
        <location line="+141"/>
        <source>line %1, column %2: not a number, got &quot;%3&quot;</source>
        <translation>第 %1 行，第 %2 列：不是数字，实际为 &quot;%3&quot;</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>line %1: expected 6 values, got %2</source>
        <translation>第 %1 行：应为 6 个数值，实际为 %2 个</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>line %1, column %2: %3</source>
        <translation>第 %1 行，第 %2 列：%3</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>no via points found: expected lines of 6 numbers</source>
        <translation>未找到途经点：每行应为 6 个数字</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Edit %1 of via point %2</source>
        <translation>编辑途经点 %2 的 %1</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Change the timing of via point %1</source>
        <translation>更改途经点 %1 的时间</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Pin via point %1 at %2 s</source>
        <translation>将途经点 %1 固定在 %2 秒</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+35"/>
        <source>Clear the pin of via point %1</source>
        <translation>清除途经点 %1 的固定时间</translation>
    </message>
    <message>
        <location line="-31"/>
        <source>Hold at via point %1 for %2 s</source>
        <translation>在途经点 %1 停留 %2 秒</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Remove the hold at via point %1</source>
        <translation>取消途经点 %1 的停留</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Change the interval bounds after via point %1</source>
        <translation>更改途经点 %1 之后的间隔范围</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>Insert a via point</source>
        <translation>插入途经点</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Duplicate a via point</source>
        <translation>创建途经点副本</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>Delete a via point</source>
        <translation>删除途经点</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Move a via point up</source>
        <translation>上移途经点</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>Move %n via points up</source>
        <translation>
            <numerusform>上移 %n 个途经点</numerusform>
        </translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Move a via point down</source>
        <translation>下移途经点</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>Move %n via points down</source>
        <translation>
            <numerusform>下移 %n 个途经点</numerusform>
        </translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Paste a via point</source>
        <translation>粘贴途经点</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>%1: at least 2 via points are needed</source>
        <translation>%1：至少需要 2 个途经点</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1: the columns are %2, but this session&apos;s via points are %3; a session has one kind of via points</source>
        <translation>%1：各列为 %2，但此会话的途经点为 %3；一个会话只有一种途经点</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Import %1</source>
        <translation>导入 %1</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>Change the total time</source>
        <translation>更改总时长</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Change faster or smoother</source>
        <translation>调整更快/更平稳</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Change the time policy</source>
        <translation>更改时间策略</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Optimise the virtual knots</source>
        <translation>优化虚拟节点</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Virtual knots at the midpoints</source>
        <translation>虚拟节点置于中点</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Change the minimum speed</source>
        <translation>更改最低速度</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Change the limit margin to %1 %</source>
        <translation>将限值余量改为 %1 %</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Change the platform</source>
        <translation>更改平台</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Change the start and end conditions</source>
        <translation>更改起止条件</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Remove the VR scene link</source>
        <translation>移除 VR 场景关联</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Link the VR scene</source>
        <translation>关联 VR 场景</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Change the VR scene link</source>
        <translation>更改 VR 场景关联</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Via points</source>
        <translation>途经点</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Hold</source>
        <translation>保持</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Generator</source>
        <translation>生成器</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Washout</source>
        <translation>洗出</translation>
    </message>
    <message>
        <location line="+69"/>
        <source>Add the segment &quot;%1&quot;</source>
        <translation>添加片段“%1”</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Script</source>
        <translation>脚本</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>Delete the segment &quot;%1&quot;</source>
        <translation>删除片段“%1”</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Move the segment &quot;%1&quot;</source>
        <translation>移动片段“%1”</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Change the segment &quot;%1&quot;</source>
        <translation>更改片段“%1”</translation>
    </message>
</context>
<context>
    <name>bs::File</name>
    <message>
        <location filename="../model/src/atomic_file.cpp" line="+48"/>
        <location line="+4"/>
        <source>%1: cannot write the file: %2</source>
        <translation>%1：无法写入文件：%2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1: cannot save the file: %2</source>
        <translation>%1：无法保存文件：%2</translation>
    </message>
</context>
<context>
    <name>bs::Gltf</name>
    <message>
        <location filename="../model/src/gltf_export.cpp" line="+53"/>
        <source>Assimp wrote a glTF that is not JSON: %1</source>
        <translation>Assimp 写出的 glTF 不是 JSON：%1</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Assimp wrote a file &quot;%1&quot; that is not a buffer of the glTF</source>
        <translation>Assimp 写出了一个不属于该 glTF 缓冲区的文件“%1”</translation>
    </message>
    <message>
        <location line="+29"/>
        <location line="+125"/>
        <location line="+26"/>
        <source>cancelled</source>
        <translation>已取消</translation>
    </message>
    <message>
        <location line="-148"/>
        <source>forward kinematics: no platform pose found for the lengths at t = %1 s</source>
        <translation>正运动学：t = %1 s 时的缸长找不到对应的平台位姿</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>a glTF file name must end in .glb (binary) or .gltf (text)</source>
        <translation>glTF 文件名必须以 .glb（二进制）或 .gltf（文本）结尾</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>a glTF export needs a scene, and the motion has none: link one in the project</source>
        <translation>glTF 导出需要场景，而该运动没有场景：请在项目中关联一个场景</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>cannot read the scene %1: %2</source>
        <translation>无法读取场景 %1：%2</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>the scene %1 has no nodes</source>
        <translation>场景 %1 没有节点</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the scene %1 has no meshes to export</source>
        <translation>场景 %1 没有可导出的网格</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>the scene has no node named &quot;%1&quot;</source>
        <translation>场景中没有名为 &quot;%1&quot; 的节点</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the platform node &quot;%1&quot; is the scene&apos;s root; pick a node below it</source>
        <translation>平台节点 &quot;%1&quot; 是场景的根节点；请选择其下的节点</translation>
    </message>
    <message>
        <location line="+66"/>
        <source>the scene&apos;s animation &quot;%1&quot; already moves the platform node &quot;%2&quot;; only the platform may move it</source>
        <translation>场景自带的动画“%1”已在移动平台节点“%2”；该节点只能由平台移动</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Assimp cannot write the glTF: %1</source>
        <translation>Assimp 无法写入 glTF：%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Assimp gives no reason</source>
        <translation>Assimp 未给出原因</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Assimp wrote more than one file for a GLB</source>
        <translation>Assimp 为一个 GLB 写出了多个文件</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Assimp failed: %1</source>
        <translation>Assimp 出错：%1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Assimp failed</source>
        <translation>Assimp 出错</translation>
    </message>
</context>
<context>
    <name>bs::GroundMotion</name>
    <message>
        <location filename="../model/src/ground_motion.cpp" line="+55"/>
        <source>%1: the file ends after %2 of the 4 header lines</source>
        <translation>%1：文件在 4 行文件头的第 %2 行后就结束了</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>%1: line 4: expected &quot;NPTS= n, DT= step SEC&quot;, got &quot;%2&quot;</source>
        <translation>%1：第 4 行：应为“NPTS= n, DT= 步长 SEC”，实际为“%2”</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1: line 4: NPTS must be a whole number from 4 to %2, got &quot;%3&quot;</source>
        <translation>%1：第 4 行：NPTS 必须是 4 到 %2 之间的整数，实际为“%3”</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1: line 4: DT must be a positive number, got &quot;%2&quot;</source>
        <translation>%1：第 4 行：DT 必须是正数，实际为“%2”</translation>
    </message>
    <message>
        <location line="+14"/>
        <location line="+58"/>
        <source>%1: line %2: not a number, got &quot;%3&quot;</source>
        <translation>%1：第 %2 行：不是数字，实际为“%3”</translation>
    </message>
    <message>
        <location line="-53"/>
        <source>%1: line %2: more values than NPTS = %3, got &quot;%4&quot;</source>
        <translation>%1：第 %2 行：数值个数多于 NPTS = %3，多出“%4”</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>%1: line %2: the file ends after %3 of the NPTS = %4 values</source>
        <translation>%1：第 %2 行：文件在 NPTS = %4 个数值中的第 %3 个之后就结束了</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>%1: line %2: expected 2 values (time [s] and acceleration), got %3</source>
        <translation>%1：第 %2 行：应有 2 个数值（时间 [s] 和加速度），实际为 %3 个</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>%1: line %2: more than %3 samples</source>
        <translation>%1：第 %2 行：样本数超过 %3 个</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1: line %2: the time must increase, got %3 s after %4 s</source>
        <translation>%1：第 %2 行：时间必须递增，%4 s 之后却是 %3 s</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>%1: a record needs at least 4 samples, got %2</source>
        <translation>%1：记录至少需要 4 个样本，实际为 %2 个</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1: line %2: the samples must be evenly spaced (every %3 s), but the time is %4 s instead of %5 s</source>
        <translation>%1：第 %2 行：样本必须等间隔（每 %3 s），但时间为 %4 s 而不是 %5 s</translation>
    </message>
</context>
<context>
    <name>bs::InputFile</name>
    <message>
        <location filename="../model/src/input_file.cpp" line="+24"/>
        <source>%1: is not a regular file (a device, a pipe or a socket cannot be read as a file)</source>
        <translation>%1：不是普通文件（设备、管道或套接字不能作为文件读取）</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1: cannot be read (%2)</source>
        <translation>%1：无法读取（%2）</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1: is a folder, not a file</source>
        <translation>%1：这是文件夹，不是文件</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1: the file is %2 MiB, more than the %3 MiB allowed</source>
        <translation>%1：文件大小为 %2 MiB，超过允许的 %3 MiB</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1: the file is larger than the %2 MiB allowed</source>
        <translation>%1：文件大于允许的 %2 MiB</translation>
    </message>
</context>
<context>
    <name>bs::Messages</name>
    <message>
        <location filename="../model/src/messages.cpp" line="+56"/>
        <source>at least two via points are needed, got %1</source>
        <translation>至少需要两个途经点，实际为 %1 个</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>stroke: the minimum must be below the maximum, got %1-%2 mm</source>
        <translation>行程：最小值必须小于最大值，实际为 %1-%2 mm</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>velocity limit of cylinder %1 must be positive, got %2 mm/s</source>
        <translation>电动缸 %1 的速度上限必须为正数，实际为 %2 mm/s</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>acceleration limit of cylinder %1 must be positive, got %2 mm/s^2</source>
        <translation>电动缸 %1 的加速度上限必须为正数，实际为 %2 mm/s^2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>minimum speed of cylinder %1 must be positive, got %2 mm/s</source>
        <translation>电动缸 %1 的最低速度必须为正数，实际为 %2 mm/s</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>start velocity of cylinder %1 is %2 mm/s, beyond the limit %3 mm/s</source>
        <translation>电动缸 %1 的起始速度为 %2 mm/s，超出限值 %3 mm/s</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>end velocity of cylinder %1 is %2 mm/s, beyond the limit %3 mm/s</source>
        <translation>电动缸 %1 的结束速度为 %2 mm/s，超出限值 %3 mm/s</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>start acceleration of cylinder %1 is %2 mm/s^2, beyond the limit %3 mm/s^2</source>
        <translation>电动缸 %1 的起始加速度为 %2 mm/s^2，超出限值 %3 mm/s^2</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>end acceleration of cylinder %1 is %2 mm/s^2, beyond the limit %3 mm/s^2</source>
        <translation>电动缸 %1 的结束加速度为 %2 mm/s^2，超出限值 %3 mm/s^2</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>via point %1 has a length that is not a number</source>
        <translation>途经点 %1 的某个缸长不是数字</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>via point %1, cylinder %2: length %3 mm is outside the stroke %4-%5 mm</source>
        <translation>途经点 %1，电动缸 %2：长度 %3 mm 超出行程 %4-%5 mm</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>total time must be a positive number of seconds, got %1 s</source>
        <translation>总时长必须是正的秒数，实际为 %1 s</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>total time %1 s is below T_min = %2 s, the least time in which cylinder %3 can travel its path at its velocity limit (eq. (23))</source>
        <translation>总时长 %1 s 低于 T_min = %2 s，即电动缸 %3 以其速度上限走完其路径所需的最短时间（式 (23)）</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>weights must be non-negative numbers, got time weight %1 and jerk weight %2</source>
        <translation>权重必须是非负数，实际时间权重为 %1，加加速度权重为 %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>time weight and jerk weight are both zero: nothing to optimise</source>
        <translation>时间权重和加加速度权重都为零：没有可优化的目标</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>time weight is zero: without a price on time the smoothest motion is infinitely slow; give a positive time weight</source>
        <translation>时间权重为零：不计时间代价时，最平稳的运动会无限缓慢；请给出正的时间权重</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the via points do not move any cylinder: a weighted plan has nothing to time</source>
        <translation>这些途经点不会使任何电动缸运动：“更快或更平稳”策略无从分配时间</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>via points %1 and %2 are the same (a dwell): a minimum speed cannot time a stop; use the fixed policy or remove the repeated via point</source>
        <translation>途经点 %1 和 %2 相同（停留）：最低速度策略无法为停顿分配时间；请使用“固定总时长”策略，或删除重复的途经点</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>the timing has %1 entries for %2 via points: give one per via point or none</source>
        <translation>时间设置有 %1 项，但途经点有 %2 个：请为每个途经点给出一项，或一项也不给</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>via point %1: an arrival time must be a finite, non-negative number of seconds (0 on the first via point), got %2 s</source>
        <translation>途经点 %1：到达时刻必须是有限且非负的秒数（第一个途经点只能为 0），实际为 %2 s</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>via point %1 is pinned at %2 s, not after via point %3, which is pinned at %4 s</source>
        <translation>途经点 %1 固定在 %2 s 到达，不晚于固定在 %4 s 到达的途经点 %3</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>via point %1 is pinned at %2 s, before %3 s, the earliest arrival cylinder %4 allows at its velocity limit (eq. (23))</source>
        <translation>途经点 %1 固定在 %2 s 到达，早于 %3 s，即电动缸 %4 在其速度限值下允许的最早到达时刻（式 (23)）</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>via point %1 is pinned at %2 s, after the total time %3 s</source>
        <translation>途经点 %1 固定在 %2 s 到达，晚于总时长 %3 s</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>via point %1 is the last one and is pinned at %2 s, but a fixed total time reaches it at %3 s (the total time less its hold); clear the pin or change the total time</source>
        <translation>途经点 %1 是最后一个点，固定到达时刻为 %2 s，但在固定总时长下它在 %3 s（总时长减去其停留）到达；请清除该固定时刻或修改总时长</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>via point %1: the equal policy does not optimise times, so it takes no pinned arrival and no interval bounds; use the fixed policy</source>
        <translation>途经点 %1：equal 策略不优化时间，因此不接受固定到达时刻和间隔上下限；请使用 fixed 策略</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>via point %1: a hold must be a finite, non-negative number of seconds, got %2 s</source>
        <translation>途经点 %1：停留时长必须是有限且非负的秒数，实际为 %2 s</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>via point %1 cannot be held: the boundary velocity or acceleration of cylinder %2 there is %3, and a hold starts and ends at rest</source>
        <translation>途经点 %1 无法停留：电动缸 %2 在该处的边界速度或加速度为 %3，而停留须在静止中开始和结束</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>the holds add up to %1 s, which leaves no time to move within the total time %2 s</source>
        <translation>停留合计 %1 s，在总时长 %2 s 内已没有运动的时间</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>via point %1: an interval bound must be a finite, non-negative number of seconds on a via point that has a next one, got %2 s</source>
        <translation>途经点 %1：间隔上下限必须是有限且非负的秒数，且只能设在后面还有途经点的途经点上，实际为 %2 s</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>via point %1: the minimum interval %2 s is above the maximum interval %3 s</source>
        <translation>途经点 %1：最小间隔 %2 s 大于最大间隔 %3 s</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>via point %1: the minimum interval %2 s is above %3 s, the longest interval the minimum speed allows (eq. (21))</source>
        <translation>途经点 %1：最小间隔 %2 s 大于 %3 s，即最低速度允许的最长间隔（式 (21)）</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>via points %1 and %2 are pinned %3 s apart, but the minimum intervals between them add up to %4 s</source>
        <translation>途经点 %1 和 %2 的固定到达时刻相隔 %3 s，但两者之间的最小间隔合计为 %4 s</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>via points %1 and %2 are pinned %3 s apart, but the maximum intervals between them add up to only %4 s</source>
        <translation>途经点 %1 和 %2 的固定到达时刻相隔 %3 s，但两者之间的最大间隔合计只有 %4 s</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>via point %1 is pinned at %2 s; no arrival within the limits was found</source>
        <translation>途经点 %1 固定在 %2 s 到达；未找到在限值内的到达时刻</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>via point %1 is pinned at %2 s; the earliest arrival within the limits is %3 s</source>
        <translation>途经点 %1 固定在 %2 s 到达；在限值内最早可在 %3 s 到达</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>position [mm]</source>
        <translation>位置 [mm]</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>velocity [mm/s]</source>
        <translation>速度 [mm/s]</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>acceleration [mm/s^2]</source>
        <translation>加速度 [mm/s^2]</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>via point miss [mm]</source>
        <translation>途经点偏差 [mm]</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>continuity</source>
        <translation>连续性</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>boundary condition</source>
        <translation>边界条件</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>timing [s]</source>
        <translation>时间安排 [s]</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Cylinder %1 is too fast at t = %2 s: %3 mm/s, its velocity limit is %4 mm/s.</source>
        <translation>电动缸 %1 在 t = %2 s 时速度过快：%3 mm/s，其速度上限为 %4 mm/s。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Cylinder %1 accelerates too hard at t = %2 s: %3 mm/s², its acceleration limit is %4 mm/s².</source>
        <translation>电动缸 %1 在 t = %2 s 时加速过猛：%3 mm/s²，其加速度上限为 %4 mm/s²。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Cylinder %1 leaves its stroke at t = %2 s: %3 mm, the stroke ends at %4 mm.</source>
        <translation>电动缸 %1 在 t = %2 s 时超出行程：%3 mm，行程极限为 %4 mm。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The timing is not kept at t = %1 s: %2 s where %3 s was asked for.</source>
        <translation>t = %1 s 处未遵守时间安排：要求 %3 s，实际为 %2 s。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Cylinder %1 breaks a limit at t = %2 s: %3 against %4.</source>
        <translation>电动缸 %1 在 t = %2 s 时超出限值：%3，限值为 %4。</translation>
    </message>
    <message>
        <location line="+14"/>
        <location line="+118"/>
        <source>Planning was cancelled.</source>
        <translation>规划已取消。</translation>
    </message>
    <message>
        <location line="-113"/>
        <source>No plan within the limits: %1.</source>
        <translation>没有在限值内的规划：%1。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>No plan within the limits: the spline system cannot be solved for these intervals.</source>
        <translation>没有满足限制的规划：在这些区间下样条方程组无法求解。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No plan within the limits. %1</source>
        <translation>无法在限值内完成规划。%1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>No plan within the limits. %1 The smallest total time with a feasible plan is %2 s.</source>
        <translation>无法在限值内完成规划。%1可行规划的最小总时长为 %2 s。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>is below the stroke minimum</source>
        <translation>低于行程下限</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>is above the stroke maximum</source>
        <translation>高于行程上限</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>exceeds the limit</source>
        <translation>超过限值</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>(finite difference of the lengths) exceeds the limit</source>
        <translation>（缸长的有限差分）超过限值</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>misses the via point</source>
        <translation>偏离途经点</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>length</source>
        <translation>缸长</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>velocity</source>
        <translation>速度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>acceleration</source>
        <translation>加速度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>time</source>
        <translation>时间</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>sample count</source>
        <translation>采样数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>duration</source>
        <translation>时长</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>rotation</source>
        <translation>旋转</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>length continuity</source>
        <translation>缸长连续性</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>velocity continuity</source>
        <translation>速度连续性</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>acceleration continuity</source>
        <translation>加速度连续性</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>start velocity</source>
        <translation>起始速度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>end velocity</source>
        <translation>结束速度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>start acceleration</source>
        <translation>起始加速度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>end acceleration</source>
        <translation>结束加速度</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>%1 at t = %2 s, cylinder %3: %4 %5 %6 %7</source>
        <translation>%1，t = %2 s，电动缸 %3：%4 %5 %6 %7</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 at t = %2 s: %3 %4 %5 %6</source>
        <translation>%1，t = %2 s：%3 %4 %5 %6</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1, cylinder %2: %3 %4 %5 %6</source>
        <translation>%1，电动缸 %2：%3 %4 %5 %6</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1: %2 %3 %4 %5</source>
        <translation>%1：%2 %3 %4 %5</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>The session has no segments.</source>
        <translation>训练课程中没有任何段。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The session only holds still: no segment moves the platform.</source>
        <translation>训练课程只有静止保持：没有任何段使平台运动。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The stop after the last segment cannot be planned: %1</source>
        <translation>无法规划最后一段之后的停止：%1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The joined session breaks a limit: %1</source>
        <translation>拼接后的训练课程超出限值：%1</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>%1 (times from the segment&apos;s start; turn on fit to limits to play it at the largest amplitude the platform allows)</source>
        <translation>%1（时间从该段开始处计；开启“适配限值”可按平台允许的最大幅值播放）</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>the motion is impossible on this platform: even at 0.1 % of its amplitude it breaks a limit.</source>
        <translation>该运动在此平台上无法实现：即使幅值降至 0.1 % 仍超出限值。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>its lead-in from the segment before cannot be planned: %1</source>
        <translation>无法规划从上一段过渡到该段的运动：%1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>a hold must last a positive number of seconds.</source>
        <translation>静止保持的时长必须为正的秒数。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>its motion is shorter than one sample.</source>
        <translation>其运动短于一个采样间隔。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Segment %1 (&quot;%2&quot;): %3</source>
        <translation>第 %1 段（“%2”）：%3</translation>
    </message>
</context>
<context>
    <name>bs::Motion</name>
    <message>
        <location filename="../model/src/motion_file.cpp" line="+272"/>
        <source>%1: scene: the project links no scene, so the scene %2 has no platform node; add a &quot;scene&quot; object with a &quot;platform_node&quot;</source>
        <translation>%1：scene：项目未关联场景，因此场景 %2 没有平台节点；请添加带有 &quot;platform_node&quot; 的 &quot;scene&quot; 对象</translation>
    </message>
    <message>
        <location line="+57"/>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>the sample rate must be %1-%2 Hz, got %3 Hz</source>
        <translation>采样率必须为 %1-%2 Hz，实际为 %3 Hz</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>the plan is %1 and is not exported: %2</source>
        <translation>规划状态为 %1，未导出：%2</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>the plan fails verification and is not exported: %1</source>
        <translation>规划未通过验证，未导出：%1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 s at %2 Hz is more than %3 samples; lower the rate</source>
        <translation>%1 s 按 %2 Hz 采样会超过 %3 个样本；请降低采样率</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>the plan has %1 segments, the project %2</source>
        <translation>规划有 %1 个段，而项目有 %2 个段</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>cue &quot;%1&quot; at %2 s is outside the motion, which lasts %3 s</source>
        <translation>提示“%1”位于 %2 s，超出了时长为 %3 s 的运动</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>cue &quot;%1&quot;: via point %2 does not exist</source>
        <translation>提示 &quot;%1&quot;：途经点 %2 不存在</translation>
    </message>
</context>
<context>
    <name>bs::MotionVerify</name>
    <message>
        <location filename="../model/src/motion_verify.cpp" line="+33"/>
        <location filename="../model/src/motion_verify_csv.cpp" line="+144"/>
        <location filename="../model/src/motion_verify_json.cpp" line="+799"/>
        <source>cannot read the file: %1</source>
        <translation>无法读取文件：%1</translation>
    </message>
    <message>
        <location filename="../model/src/motion_verify_samples.cpp" line="+67"/>
        <source>not valid JSON at offset %1 (%2): a truncated or damaged file</source>
        <translation>偏移 %1 处不是有效的 JSON（%2）：文件被截断或已损坏</translation>
    </message>
    <message>
        <location filename="../model/src/motion_verify.cpp" line="+8"/>
        <source>not a Balance Studio motion file (expected a %1 JSON file, a %2 file or an exported glTF)</source>
        <translation>不是 Balance Studio 运动文件（应为 %1 JSON 文件、%2 文件或导出的 glTF）</translation>
    </message>
    <message>
        <location line="+13"/>
        <location filename="../model/src/motion_verify_samples.cpp" line="-48"/>
        <location line="+41"/>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <location filename="../model/src/motion_verify_json.cpp" line="-725"/>
        <source>must be &quot;%1&quot;, got %2</source>
        <translation>必须为 &quot;%1&quot;，实际为 %2</translation>
    </message>
    <message>
        <location line="+10"/>
        <location filename="../model/src/motion_verify_samples.cpp" line="+39"/>
        <source>nothing</source>
        <translation>无</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>this verifier reads version %1, got %2</source>
        <translation>此校验器读取版本 %1，实际为 %2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>no number</source>
        <translation>非数字</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>must be [min, max] with min &lt; max</source>
        <translation>必须为 [min, max]，且 min &lt; max</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+4"/>
        <location line="+24"/>
        <location line="+103"/>
        <source>must be a list of 6 numbers</source>
        <translation>必须是含 6 个数字的列表</translation>
    </message>
    <message>
        <location line="-123"/>
        <source>limits must be positive</source>
        <translation>限值必须为正数</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>must be a positive number</source>
        <translation>必须是正数</translation>
    </message>
    <message>
        <location line="+21"/>
        <location line="+3"/>
        <location line="+16"/>
        <source>knots, knot %1</source>
        <translation>knots，第 %1 个节点</translation>
    </message>
    <message>
        <location line="-18"/>
        <source>time_s is missing</source>
        <translation>缺少 time_s</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>is not after the previous knot</source>
        <translation>不晚于前一节点</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>via_point must be %1 (or %2 after a hold), got %3</source>
        <translation>via_point 必须为 %1（停留之后为 %2），实际为 %3</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>need the real knots and two virtual knots per move</source>
        <translation>需要真实节点，且每段运动有两个虚拟节点</translation>
    </message>
    <message>
        <location line="+4"/>
        <location filename="../model/src/motion_verify_samples.cpp" line="+36"/>
        <source>must start at</source>
        <translation>必须起始于</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>must end at total_time_s</source>
        <translation>必须结束于 total_time_s</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 rows for %2 real knots</source>
        <translation>%1 行与 %2 个实际节点不符</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>via_points_mm, via point %1</source>
        <translation>via_points_mm，途经点 %1</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>must hold 6 cylinders</source>
        <translation>必须包含 6 个电动缸</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>pieces.cylinders, cylinder %1</source>
        <translation>pieces.cylinders，电动缸 %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 pieces for %2 knots</source>
        <translation>%1 个分段与 %2 个节点不符</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>pieces.cylinders, cylinder %1, piece %2</source>
        <translation>pieces.cylinders，电动缸 %1，第 %2 段</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>must be 4 numbers [a, b, c, d]</source>
        <translation>必须为 4 个数字 [a, b, c, d]</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>must be a number from 10 to 1000</source>
        <translation>必须是 10 到 1000 之间的数字</translation>
    </message>
    <message>
        <location filename="../model/src/motion_verify_csv.cpp" line="-104"/>
        <location filename="../model/src/motion_verify_json.cpp" line="+10"/>
        <location line="+524"/>
        <source>is given more than once</source>
        <translation>出现了不止一次</translation>
    </message>
    <message>
        <location filename="../model/src/motion_verify_json.cpp" line="-517"/>
        <source>%1 samples, but samples.count says %2</source>
        <translation>有 %1 个样本，但 samples.count 为 %2</translation>
    </message>
    <message>
        <location line="+379"/>
        <location line="+7"/>
        <source>samples.data, sample %1</source>
        <translation>samples.data，第 %1 个样本</translation>
    </message>
    <message>
        <location line="-6"/>
        <source>must be 19 numbers (t, 6 lengths, 6 velocities, 6 accelerations)</source>
        <translation>必须为 19 个数字（t、6 个长度、6 个速度、6 个加速度）</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>value %1 is not a finite number</source>
        <translation>第 %1 个值不是有限数</translation>
    </message>
    <message>
        <location line="+55"/>
        <source>needs a via_point from 1 to %1 (or null) and a time_s</source>
        <translation>需要 1 到 %1 之间的 via_point（或 null）以及 time_s</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>is outside the motion, which ends at</source>
        <translation>超出运动范围，运动结束于</translation>
    </message>
    <message>
        <location filename="../model/src/motion_verify_samples.cpp" line="-38"/>
        <source>the samples do not match their checksum (the file says %1, the samples give %2): the file is damaged or was edited</source>
        <translation>样本与其校验和不符（文件中为 %1，样本计算得 %2）：文件已损坏或被编辑过</translation>
    </message>
    <message>
        <location filename="../model/src/motion_verify_json.cpp" line="-282"/>
        <location line="+137"/>
        <source>differs from the declared</source>
        <translation>不同于声明值</translation>
    </message>
    <message>
        <location line="-240"/>
        <source>%1 holds listed, the knots hold %2 times</source>
        <translation>列出了 %1 次停留，节点中停留 %2 次</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>holds, hold %1 at via point %2</source>
        <translation>停留，第 %1 次停留（途经点 %2）</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>must be {&quot;via_point&quot;: %1, &quot;start_s&quot;: %2, &quot;end_s&quot;: %3}, as the knots give</source>
        <translation>必须为 {&quot;via_point&quot;: %1, &quot;start_s&quot;: %2, &quot;end_s&quot;: %3}，与节点一致</translation>
    </message>
    <message>
        <location line="+15"/>
        <location line="+35"/>
        <source>leaves the hold, which stays at</source>
        <translation>离开了停留位置，停留位置为</translation>
    </message>
    <message>
        <location line="-28"/>
        <location line="+8"/>
        <location line="+24"/>
        <location line="+4"/>
        <source>breaks the hold, which allows at most</source>
        <translation>破坏了停留，停留最多允许</translation>
    </message>
    <message>
        <location line="-16"/>
        <source>samples, sample %1 in hold %2 at via point %3</source>
        <translation>样本，第 %1 个样本（第 %2 次停留，途经点 %3）</translation>
    </message>
    <message>
        <location line="+88"/>
        <location line="+5"/>
        <location line="+13"/>
        <location line="+8"/>
        <location line="+11"/>
        <location line="+6"/>
        <location line="+6"/>
        <location line="+39"/>
        <source>pieces</source>
        <translation>pieces</translation>
    </message>
    <message>
        <location line="-49"/>
        <location line="+6"/>
        <location line="+6"/>
        <source>jumps: piece end vs next piece start</source>
        <translation>不连续：本段终点与下一段起点</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>pieces, via point %1</source>
        <translation>pieces，途经点 %1</translation>
    </message>
    <message>
        <location filename="../model/src/motion_verify_samples.cpp" line="+25"/>
        <source>differs from what %1 Hz over %2 s needs</source>
        <translation>不同于 %1 Hz、%2 s 所需的值</translation>
    </message>
    <message>
        <location filename="../model/src/motion_verify_json.cpp" line="+51"/>
        <location filename="../model/src/motion_verify_samples.cpp" line="+12"/>
        <source>samples, sample %1</source>
        <translation>samples，第 %1 个样本</translation>
    </message>
    <message>
        <location filename="../model/src/motion_verify_samples.cpp" line="+3"/>
        <source>must end at the total time</source>
        <translation>必须结束于总时长</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>does not rise at %1 Hz: expected</source>
        <translation>未按 %1 Hz 递增：应为</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>last step is not within 0.5-1.5 periods</source>
        <translation>最后一步不在 0.5-1.5 个周期内</translation>
    </message>
    <message>
        <location filename="../model/src/motion_verify_json.cpp" line="+2"/>
        <source>differs from its piece, which gives</source>
        <translation>与所属分段不符，分段给出</translation>
    </message>
    <message>
        <location filename="../model/src/motion_verify_samples.cpp" line="-127"/>
        <source>%1 %3 is outside the (0, %2] %3 a project file allows</source>
        <translation>%1 %3 超出项目文件允许的 (0, %2] %3 范围</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>must be a number above 0 and at most 100, got %1</source>
        <translation>必须是大于 0 且不大于 100 的数字，实际为 %1</translation>
    </message>
    <message>
        <location line="+131"/>
        <location line="+16"/>
        <source>samples %1-%2</source>
        <translation>样本 %1-%2</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>the scene file &quot;%1&quot; does not exist (looked for %2)</source>
        <translation>场景文件 &quot;%1&quot; 不存在（查找位置：%2）</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>the scene file &quot;%1&quot; has changed (SHA-256 now %2, the motion file says %3)</source>
        <translation>场景文件 &quot;%1&quot; 已更改（当前 SHA-256 为 %2，运动文件中为 %3）</translation>
    </message>
    <message>
        <location line="+6"/>
        <location line="+4"/>
        <source>the scene has no node named &quot;%1&quot;</source>
        <translation>场景中没有名为 &quot;%1&quot; 的节点</translation>
    </message>
    <message>
        <location filename="../model/src/motion_verify_json.cpp" line="+96"/>
        <source>file, sha256 and platform_node are required</source>
        <translation>file、sha256 和 platform_node 为必填项</translation>
    </message>
    <message>
        <location line="+10"/>
        <location line="+7"/>
        <location line="+10"/>
        <source>scene.cues, cue %1</source>
        <translation>scene.cues，第 %1 个提示</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>is not the time of via point %1:</source>
        <translation>不是途经点 %1 的时间：</translation>
    </message>
    <message>
        <location filename="../model/src/motion_verify_csv.cpp" line="-9"/>
        <source>the header is truncated</source>
        <translation>文件头被截断</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>must be &quot;%1&quot;</source>
        <translation>必须为 &quot;%1&quot;</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>this verifier reads version %1, got &quot;%2&quot;</source>
        <translation>此校验器读取版本 %1，实际为 &quot;%2&quot;</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>a header number is missing</source>
        <translation>文件头缺少一个数字</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>must be 10-1000 Hz with a positive total time</source>
        <translation>必须为 10-1000 Hz，且总时长为正数</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>must be min,max</source>
        <translation>必须为 min,max</translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+4"/>
        <source>must be 6 numbers</source>
        <translation>必须为 6 个数字</translation>
    </message>
    <message>
        <location line="+43"/>
        <source>line %1 of the samples: must be 7 numbers (t, L1..L6)</source>
        <translation>样本第 %1 行：必须为 7 个数字（t, L1..L6）</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>%1 samples, but the header says %2</source>
        <translation>有 %1 个样本，但文件头为 %2</translation>
    </message>
    <message>
        <location filename="../model/src/motion_verify_gltf.cpp" line="+39"/>
        <location line="+117"/>
        <source>cannot read the glTF: %1</source>
        <translation>无法读取 glTF：%1</translation>
    </message>
    <message>
        <location line="-109"/>
        <source>the glTF has two animations named &quot;%1&quot;</source>
        <translation>glTF 中有两个名为“%1”的动画</translation>
    </message>
    <message numerus="yes">
        <location line="+5"/>
        <source>the glTF has no animation named &quot;%1&quot; (it has %n other animation(s))</source>
        <translation>
            <numerusform>glTF 中没有名为“%1”的动画（另有 %n 个其他动画）</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+5"/>
        <source>the animation &quot;%1&quot; must move one node, it moves %n</source>
        <translation>
            <numerusform>动画“%1”必须只移动一个节点，但它移动了 %n 个</numerusform>
        </translation>
    </message>
    <message>
        <location line="+6"/>
        <source>the animation moves a node the scene does not have: &quot;%1&quot;</source>
        <translation>动画移动了场景中不存在的节点：&quot;%1&quot;</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>the animation &quot;%1&quot; also moves the platform node &quot;%2&quot;</source>
        <translation>动画“%1”也在移动平台节点“%2”</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>the animation&apos;s translation, rotation and scale keys differ in number (%1, %2, %3)</source>
        <translation>动画的平移、旋转和缩放关键帧数量不一致（%1、%2、%3）</translation>
    </message>
    <message>
        <location line="+11"/>
        <location line="+10"/>
        <source>animation, key 2</source>
        <translation>动画，第 2 个关键帧</translation>
    </message>
    <message>
        <location line="-8"/>
        <source>is not after the first key:</source>
        <translation>不在第一个关键帧之后：</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>gives a sample rate outside %1-%2 Hz:</source>
        <translation>给出的采样率超出 %1-%2 Hz：</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>animation, last key</source>
        <translation>动画，最后一个关键帧</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>is outside the (0, %1] s a motion may last:</source>
        <translation>超出运动允许的 (0, %1] s：</translation>
    </message>
    <message>
        <location line="+22"/>
        <location line="+11"/>
        <source>animation, key %1</source>
        <translation>动画，第 %1 个关键帧</translation>
    </message>
    <message>
        <location line="-9"/>
        <source>of the rotation differs from the translation&apos;s:</source>
        <translation>（旋转）与平移的时间不同：</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>is not a unit quaternion:</source>
        <translation>不是单位四元数：</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>differs from the last key:</source>
        <translation>与最后一个关键帧不符：</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>cannot read the glTF</source>
        <translation>无法读取 glTF</translation>
    </message>
</context>
<context>
    <name>bs::Pipeline</name>
    <message>
        <location filename="../model/src/pipeline.cpp" line="+47"/>
        <source>a total time applies to the fixed and equal policies only, but the policy is %1</source>
        <translation>总时间仅适用于 fixed 和 equal 策略，但当前策略为 %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1: the policy %2 needs a total time, and the project gives none</source>
        <translation>%1：策略 %2 需要总时间，但项目未给出</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>the shortest feasible time is searched for the fixed policy only, but the policy is %1</source>
        <translation>最短可行时长仅针对 fixed 策略搜索，但当前策略为 %1</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>The export was cancelled; nothing was written.</source>
        <translation>导出已取消，未写入任何文件。</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>%1: there is no plan to export</source>
        <translation>%1：没有可导出的规划</translation>
    </message>
    <message>
        <location line="+71"/>
        <source>%1: the folder %2 does not exist</source>
        <translation>%1：文件夹 %2 不存在</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1: the folder %2 cannot be written</source>
        <translation>%1：文件夹 %2 不可写入</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1: is a folder, not a file</source>
        <translation>%1：这是文件夹，不是文件</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>%1: this is a file the plan is made from; the export would replace it, choose another name</source>
        <translation>%1：这是规划所依据的文件；导出会覆盖它，请换一个文件名</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1: a glTF export needs a scene, and the project links none; add a &quot;scene&quot; object</source>
        <translation>%1：glTF 导出需要场景，但项目未关联场景；请添加 &quot;scene&quot; 对象</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>%1: this is %2, not a Balance Studio project</source>
        <translation>%1：这是%2，不是 Balance Studio 项目</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1: this project is a session of %2 segments; a time policy, a total time or a shortest-time search applies to a single script only</source>
        <translation>%1：此项目是由 %2 个段组成的训练课程；时间策略、总时间或最短时间搜索只适用于单个脚本</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>%1: the segments&apos; cues are not exported: the project links no scene</source>
        <translation>%1：各段的提示不会被导出：项目没有关联场景</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>%1: segment %2 (&quot;%3&quot;): its transitions move a cylinder %4 mm beyond the lengths the segments around them reach; a fade (ramp_s) lets it start and end at rest</source>
        <translation>%1：第 %2 段（“%3”）：其过渡运动使某个电缸超出相邻各段所达长度 %4 mm；设置淡入淡出（ramp_s）可让该段从静止开始并在静止结束</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>%1: the export failed: %2</source>
        <translation>%1：导出失败：%2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1: the export failed</source>
        <translation>%1：导出失败</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>a binary glTF scene</source>
        <translation>二进制 glTF 场景</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>a motion CSV</source>
        <translation>运动 CSV 文件</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>a recording of the trainee&apos;s joints (import it to make a project)</source>
        <translation>受训者关节的记录（导入它即可生成项目）</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>a glTF scene</source>
        <translation>glTF 场景</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>a motion file</source>
        <translation>运动文件</translation>
    </message>
</context>
<context>
    <name>bs::Project</name>
    <message>
        <location filename="../model/src/project.cpp" line="+62"/>
        <source>unknown preset &quot;%1&quot;; known presets: %2</source>
        <translation>未知预设 &quot;%1&quot;；已知预设：%2</translation>
    </message>
    <message>
        <location line="+70"/>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <location filename="../model/src/project_reader.cpp" line="+122"/>
        <source>nothing</source>
        <translation>无</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>%1, cylinder %2</source>
        <translation>%1，电动缸 %2</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>via point %1</source>
        <translation>途经点 %1</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>%1: %2: %3</source>
        <translation>%1：%2：%3</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1: %2: %3, got %4</source>
        <translation>%1：%2：%3，实际为 %4</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>a required key is missing</source>
        <translation>缺少必需的键</translation>
    </message>
    <message>
        <location line="+14"/>
        <location line="+844"/>
        <source>unknown key; known keys here: %1</source>
        <translation>未知的键；此处可用的键：%1</translation>
    </message>
    <message>
        <location line="-834"/>
        <source>must be an object</source>
        <translation>必须是对象</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>must be a string</source>
        <translation>必须是字符串</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>must be a number</source>
        <translation>必须是数字</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>must be a finite number</source>
        <translation>必须是有限数</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>must be within ±%1</source>
        <translation>必须在 ±%1 以内</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>must be positive</source>
        <translation>必须为正数</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>must not be negative</source>
        <translation>不能为负数</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>must be below %1</source>
        <translation>必须小于 %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>must be at most %1</source>
        <translation>不能大于 %1</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>must be a number or a list of 6 numbers (one per cylinder)</source>
        <translation>必须是一个数字，或含 6 个数字的列表（每个电动缸一个）</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>must be a list of 6 points [x, y, z] (one per cylinder)</source>
        <translation>必须是含 6 个点 [x, y, z] 的列表（每个电动缸一个）</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>must be a list of 3 numbers [x, y, z]</source>
        <translation>必须是含 3 个数字 [x, y, z] 的列表</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>must be a list of 2 numbers [min, max]</source>
        <translation>必须是含 2 个数字 [min, max] 的列表</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>the minimum must be below the maximum</source>
        <translation>最小值必须小于最大值</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>must be an object such as {&quot;preset&quot;: &quot;g-balance&quot;}</source>
        <translation>必须是对象，例如 {&quot;preset&quot;: &quot;g-balance&quot;}</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>a preset cannot name another preset</source>
        <translation>预设不能引用另一个预设</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>unknown preset; known presets: %1</source>
        <translation>未知预设；已知预设：%1</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>give either semi_regular or base_joints_mm and platform_joints_mm, not both</source>
        <translation>请给出 semi_regular，或给出 base_joints_mm 和 platform_joints_mm，不能同时给出</translation>
    </message>
    <message>
        <location line="+55"/>
        <source>is a percentage from 1 to 100 (write 90 for 90 %), got %1</source>
        <translation>应为 1 到 100 之间的百分数（90 % 写作 90），实际为 %1</translation>
    </message>
    <message>
        <location line="+50"/>
        <source>must be &quot;%1&quot;</source>
        <translation>必须为 &quot;%1&quot;</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>must be a whole number</source>
        <translation>必须是整数</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>the file is from a newer Balance Studio; supported versions: %1</source>
        <translation>该文件来自更新版本的 Balance Studio；支持的版本：%1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>unsupported version; supported versions: %1</source>
        <translation>不支持的版本；支持的版本：%1</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>must be a list of rows</source>
        <translation>必须是由行组成的列表</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>at least 2 via points are needed</source>
        <translation>至少需要 2 个途经点</translation>
    </message>
    <message>
        <location line="+15"/>
        <location line="+788"/>
        <source>must be a list of 6 numbers [x, y, z, roll, pitch, yaw]</source>
        <translation>必须是含 6 个数字 [x, y, z, roll, pitch, yaw] 的列表</translation>
    </message>
    <message>
        <location line="-785"/>
        <source>must be a list of 6 cylinder lengths [L1, ..., L6]</source>
        <translation>必须是含 6 个缸长 [L1, ..., L6] 的列表</translation>
    </message>
    <message>
        <location line="+64"/>
        <location line="+769"/>
        <source>unknown kind; known kinds: %1</source>
        <translation>未知类型；已知类型：%1</translation>
    </message>
    <message>
        <location line="-744"/>
        <source>time_weight and jerk_weight cannot both be zero</source>
        <translation>time_weight 和 jerk_weight 不能同时为零</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>must not be empty</source>
        <translation>不能为空</translation>
    </message>
    <message>
        <location line="+6"/>
        <location line="+704"/>
        <source>must not contain control characters</source>
        <translation>不能包含控制字符</translation>
    </message>
    <message>
        <location line="-672"/>
        <source>must be 64 lower-case hexadecimal digits</source>
        <translation>必须是 64 位小写十六进制数字</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>must be a list of cues</source>
        <translation>必须是由提示组成的列表</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1, cue %2</source>
        <translation>%1，第 %2 个提示</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>a cue needs exactly one of via_point and time_s</source>
        <translation>提示必须且只能给出 via_point 和 time_s 之一</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>a session cannot tie a cue to a via point: give the segment a &quot;cue&quot; (it fires at the segment&apos;s start) or give the cue a time_s</source>
        <translation>会话不能把提示绑定到途经点：请给片段一个 &quot;cue&quot;（在片段开始时触发），或给提示一个 time_s</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>must be a via point from 1 to %1</source>
        <translation>必须是 1 到 %1 之间的途经点编号</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>must be a list such as [{&quot;via_point&quot;: 3, &quot;arrival_s&quot;: 4.0}]</source>
        <translation>必须是列表，例如 [{&quot;via_point&quot;: 3, &quot;arrival_s&quot;: 4.0}]</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>via point %1 is timed already by %2[%3]</source>
        <translation>途经点 %1 已由 %2[%3] 设置了时间</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>must be &quot;midpoint&quot; or &quot;optimized&quot;</source>
        <translation>必须为 &quot;midpoint&quot; 或 &quot;optimized&quot;</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>must be true or false</source>
        <translation>必须为 true 或 false</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>must be a whole number from %1 to %2</source>
        <translation>必须是 %1 到 %2 之间的整数</translation>
    </message>
    <message>
        <location line="+40"/>
        <source>unknown axis; known axes: %1</source>
        <translation>未知的轴；可用的轴：%1</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>must be a list of 1 to %1 axes such as [{&quot;axis&quot;: &quot;roll&quot;, &quot;amplitude&quot;: 2}]</source>
        <translation>必须是包含 1 到 %1 个轴的列表，例如 [{&quot;axis&quot;: &quot;roll&quot;, &quot;amplitude&quot;: 2}]</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>%1, axis %2</source>
        <translation>%1，第 %2 个轴</translation>
    </message>
    <message>
        <location line="+76"/>
        <source>must be at most half of duration_s (%1 s)</source>
        <translation>不得超过 duration_s 的一半（%1 秒）</translation>
    </message>
    <message>
        <location line="+69"/>
        <source>unknown type; known types: %1</source>
        <translation>未知的类型；可用的类型：%1</translation>
    </message>
    <message>
        <location line="+105"/>
        <source>unknown spectrum; known spectra: %1</source>
        <translation>未知的波谱；可用的波谱：%1</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>must be at least 1</source>
        <translation>必须至少为 1</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>unknown source; known sources: %1</source>
        <translation>未知的来源；可用的来源：%1</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>unknown unit; known units: %1</source>
        <translation>未知的单位；可用的单位：%1</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>must be at least twice base_frequency_hz (%1 Hz), so that there is at least one component</source>
        <translation>必须至少为 base_frequency_hz 的两倍（%1 Hz），才能至少有一个分量</translation>
    </message>
    <message>
        <location line="+45"/>
        <source>segments, segment %1</source>
        <translation>segments，第 %1 个片段</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>segments, segment %1 (&quot;%2&quot;)</source>
        <translation>segments，第 %1 个片段（“%2”）</translation>
    </message>
    <message>
        <location line="+57"/>
        <source>a session has one kind of via points: give %1, as its other segments do</source>
        <translation>一个会话只有一种途经点：请像其他片段一样使用 %1</translation>
    </message>
    <message>
        <location line="+66"/>
        <source>must be a list such as [{&quot;name&quot;: &quot;Rest&quot;, &quot;kind&quot;: &quot;hold&quot;, &quot;duration_s&quot;: 5}]</source>
        <translation>必须是列表，例如 [{&quot;name&quot;: &quot;Rest&quot;, &quot;kind&quot;: &quot;hold&quot;, &quot;duration_s&quot;: 5}]</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>at most %1 segments</source>
        <translation>最多 %1 个片段</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>line %1, column %2 (offset %3)</source>
        <translation>第 %1 行，第 %2 列（偏移 %3）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>not valid JSON: %1</source>
        <translation>不是有效的 JSON：%1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>top level</source>
        <translation>顶层</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>must be a JSON object</source>
        <translation>必须是 JSON 对象</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>is given more than once</source>
        <translation>出现了不止一次</translation>
    </message>
    <message>
        <location line="+87"/>
        <source>give either via_points or joint_via_points_mm, not both</source>
        <translation>请给出 via_points 或 joint_via_points_mm，不能同时给出</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>a required key is missing (or give joint_via_points_mm)</source>
        <translation>缺少必需的键（或请给出 joint_via_points_mm）</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>in a session the via points belong to its via_points segments: give an empty list []</source>
        <translation>在会话中，途经点属于其 via_points 片段：请给出空列表 []</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>in a session the timing belongs to its via_points segments</source>
        <translation>在会话中，时间设置属于其 via_points 片段</translation>
    </message>
    <message>
        <location filename="../model/src/project_writer.cpp" line="+424"/>
        <source>%1 was not saved: it could not be opened again (%2)</source>
        <translation>%1 未保存：保存后将无法再次打开（%2）</translation>
    </message>
</context>
<context>
    <name>bs::Recording</name>
    <message>
        <location filename="../model/src/recording.cpp" line="+190"/>
        <source>%1, line %2: unknown units &quot;%3&quot; (the units line reads &quot;# units: m&quot; or &quot;# units: mm&quot;)</source>
        <translation>%1，第 %2 行：未知单位“%3”（单位行应为“# units: m”或“# units: mm”）</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1, line %2: the units line &quot;%3&quot; must come before the first sample (line %4)</source>
        <translation>%1，第 %2 行：单位行“%3”必须位于第一个采样（第 %4 行）之前</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1, line %2: the units &quot;%3&quot; contradict those of line %4</source>
        <translation>%1，第 %2 行：单位“%3”与第 %4 行的单位矛盾</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>%1, line %2: an event reads &quot;# EVENT A - COUNT 1&quot; with a letter from A to F, got &quot;%3&quot;</source>
        <translation>%1，第 %2 行：事件应写作“# EVENT A - COUNT 1”，字母为 A 到 F，实际为“%3”</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>%1, line %2: no header: the first line that is not a comment names the columns (time_s or TimeStamp, LHip.PosX, ..., Trunk.Pitch), got &quot;%3&quot;</source>
        <translation>%1，第 %2 行：没有表头：第一个非注释行应列出各列名称（time_s 或 TimeStamp、LHip.PosX、……、Trunk.Pitch），实际为“%3”</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>%1, line %2: columns %3 (%4) and %5 (%6) name the same value</source>
        <translation>%1，第 %2 行：第 %3 列（%4）和第 %5 列（%6）表示同一个量</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>a Balance Studio project</source>
        <translation>Balance Studio 项目</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1: this is %2, not a recording</source>
        <translation>%1：这是%2，不是记录文件</translation>
    </message>
    <message>
        <location line="+37"/>
        <location line="+25"/>
        <source>%1, line %2, column %3 (%4): &quot;%5&quot; is not a number</source>
        <translation>%1，第 %2 行，第 %3 列（%4）：“%5”不是数字</translation>
    </message>
    <message>
        <location line="-21"/>
        <source>%1, line %2, column %3 (%4): the time must be a finite number, got &quot;%5&quot;</source>
        <translation>%1，第 %2 行，第 %3 列（%4）：时间必须是有限的数字，实际为“%5”</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>%1, line %2, column %3 (%4): %5 %6 is farther than %7 m from the origin</source>
        <translation>%1，第 %2 行，第 %3 列（%4）：%5 %6 距原点超过 %7 m</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1, line %2, column %3 (%4): %5 degrees is more than the %6 degrees a trunk may tilt</source>
        <translation>%1，第 %2 行，第 %3 列（%4）：%5 度超过躯干可倾斜的 %6 度</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>%1, line %2, column %3 (%4): the time %5 s is before the previous sample&apos;s, %6 s (line %7)</source>
        <translation>%1，第 %2 行，第 %3 列（%4）：时间 %5 s 早于上一个采样的时间 %6 s（第 %7 行）</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1, line %2, column %3 (%4): the time %5 s is that of line %6, with other values</source>
        <translation>%1，第 %2 行，第 %3 列（%4）：时间 %5 s 与第 %6 行相同，但数值不同</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>%1, line %2, column %3 (%4): %5 s is more than %6 s after the first sample (line %7)</source>
        <translation>%1，第 %2 行，第 %3 列（%4）：%5 s 比第一个采样（第 %7 行）晚了超过 %6 s</translation>
    </message>
    <message>
        <location line="+100"/>
        <source>%1, lines %2 to %3 (%4 s to %5 s): the recording begins without a complete frame: %6</source>
        <translation>%1，第 %2 至 %3 行（%4 s 至 %5 s）：记录开头没有完整的帧：%6</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>%1, lines %2 to %3 (%4 s to %5 s): the recording ends without a complete frame: %6</source>
        <translation>%1，第 %2 至 %3 行（%4 s 至 %5 s）：记录结尾没有完整的帧：%6</translation>
    </message>
    <message>
        <location line="-223"/>
        <source>%1, line %2: the header has no time column (time_s or TimeStamp)</source>
        <translation>%1，第 %2 行：表头中没有时间列（time_s 或 TimeStamp）</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1, line %2: the header has no column &quot;%3&quot; (a recording has the six joints&apos; PosX, PosY and PosZ, Trunk.Roll and Trunk.Pitch)</source>
        <translation>%1，第 %2 行：表头中没有“%3”列（记录需包含六个关节的 PosX、PosY 和 PosZ，以及 Trunk.Roll 和 Trunk.Pitch）</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>%1, line %2: %3 cells, but the header (line %4) has %5</source>
        <translation>%1，第 %2 行：有 %3 个单元格，但表头（第 %4 行）有 %5 个</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+250"/>
        <source>%1, line %2: more than %3 samples</source>
        <translation>%1，第 %2 行：采样数超过 %3 个</translation>
    </message>
    <message>
        <location line="-399"/>
        <source>empty cell in %1 (column %2)</source>
        <translation>%1 中有空单元格（第 %2 列）</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>NaN in %1 (column %2)</source>
        <translation>%1 中有 NaN（第 %2 列）</translation>
    </message>
    <message>
        <location line="+232"/>
        <source>a duplicate of line %1, dropped</source>
        <translation>与第 %1 行重复，已丢弃</translation>
    </message>
    <message>
        <location line="-224"/>
        <source>repeated frame</source>
        <translation>重复的帧</translation>
    </message>
    <message>
        <location line="+284"/>
        <source>%1: the file is empty: a recording has a header line and at least 2 samples</source>
        <translation>%1：文件为空：记录需要一个表头行和至少 2 个采样</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1: no header: every line is a comment or empty</source>
        <translation>%1：没有表头：每一行都是注释或空行</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>%1: a recording needs at least 2 samples after its header (line %2), the file has %3</source>
        <translation>%1：记录的表头（第 %2 行）之后至少需要 2 个采样，该文件只有 %3 个</translation>
    </message>
    <message>
        <location line="+79"/>
        <source>a jump in time from %1 s to %2 s (the median step is %3 s)</source>
        <translation>时间从 %1 s 跳到 %2 s（步长中位数为 %3 s）</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1, lines %2 to %3: no complete frame for %4 s (from %5 s to %6 s: %7), more than the %8 s the reader bridges</source>
        <translation>%1，第 %2 至 %3 行：%4 s 内没有完整的帧（%5 s 至 %6 s：%7），超过读取器可填补的 %8 s</translation>
    </message>
</context>
<context>
    <name>bs::RecordingImport</name>
    <message>
        <location filename="../model/src/recording_import.cpp" line="+47"/>
        <source>import setting %1: expected %2 to %3, got %4</source>
        <translation>导入设置 %1：应为 %2 至 %3，实际为 %4</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>import setting %1: expected a fraction between 0 and 1 (both excluded), got %2</source>
        <translation>导入设置 %1：应为 0 与 1 之间的比例（不含 0 和 1），实际为 %2</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>import setting weights: expected four finite weights of 0 or more with a positive sum, got %1</source>
        <translation>导入设置 weights：应为四个不小于 0 的有限权重，且其和为正，实际为 %1</translation>
    </message>
    <message>
        <location line="+98"/>
        <source>recording</source>
        <translation>记录</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1: expected at least 2 samples with a time each, got %2 samples and %3 times</source>
        <translation>%1：至少需要 2 个各带时间的样本，实际为 %2 个样本和 %3 个时间</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1: sample 1: time %2 s is not a number</source>
        <translation>%1：样本 1：时间 %2 s 不是数字</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1: sample %2: time %3 s does not follow %4 s</source>
        <translation>%1：样本 %2：时间 %3 s 不在 %4 s 之后</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>%1: the recording lasts %2 s, shorter than one interval of %3 s</source>
        <translation>%1：记录时长 %2 s，短于一个 %3 s 的间隔</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>platform: at home cylinder %1 is %2 mm long, not %3 mm inside the stroke %4-%5 mm</source>
        <translation>平台：处于初始位置时电动缸 %1 长 %2 mm，未在行程 %4-%5 mm 之内留出 %3 mm</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Imported recording</source>
        <translation>导入的记录</translation>
    </message>
    <message numerus="yes">
        <location line="+5"/>
        <source>Lines %1-%2: %n missing frames bridged between %3 s and %4 s (%5)</source>
        <translation>
            <numerusform>第 %1-%2 行：在 %3 s 与 %4 s 之间补齐了 %n 个缺失帧（%5）</numerusform>
        </translation>
    </message>
    <message>
        <location line="+24"/>
        <source>%1: the joints or the trunk tilt at %2 s are not numbers</source>
        <translation>%1：%2 s 处的关节位置或躯干倾斜不是数字</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Via point %1 at %2 s: clamped to %3 % of the recorded motion (%4 mm and %5 deg closer to home) to stay %6 mm inside the stroke</source>
        <translation>途经点 %1（%2 s）：限幅为记录运动的 %3 %（向初始位置靠近 %4 mm 和 %5 deg），以保持在行程内 %6 mm</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>The last %1 s of the recording, after %2 s, are not used: they are shorter than one interval of %3 s</source>
        <translation>记录在 %2 s 之后的最后 %1 s 未被使用：它短于一个 %3 s 的间隔</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Via point 1 is tilted (roll %1 deg, pitch %2 deg, the trunk&apos;s tilt at the start): the platform leans so before the script begins; a tilt gain of 0 keeps it level</source>
        <translation>途经点 1 是倾斜的（横滚 %1 度，俯仰 %2 度，即开始时躯干的倾斜）：平台在脚本开始前先倾斜到该位姿；倾斜增益设为 0 可保持水平</translation>
    </message>
</context>
<context>
    <name>bs::Recovery</name>
    <message>
        <location filename="../model/src/recovery.cpp" line="+119"/>
        <source>%1: not a recovery file of this version</source>
        <translation>%1：不是此版本的恢复文件</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>%1: cannot read the file: %2</source>
        <translation>%1：无法读取文件：%2</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>%1: cannot make the folder</source>
        <translation>%1：无法创建文件夹</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>%1: cannot write a recovery file in the folder</source>
        <translation>%1：无法在该文件夹中写入恢复文件</translation>
    </message>
</context>
<context>
    <name>bs::Scene</name>
    <message>
        <location filename="../model/src/scene_link.cpp" line="+46"/>
        <source>%1: cannot read the file: %2</source>
        <translation>%1：无法读取文件：%2</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>%1: the scene file does not exist</source>
        <translation>%1：场景文件不存在</translation>
    </message>
    <message>
        <location line="+25"/>
        <location filename="../model/src/scene_mesh.cpp" line="+88"/>
        <source>%1: cannot read the scene: %2</source>
        <translation>%1：无法读取场景：%2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>no nodes found</source>
        <translation>未找到节点</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>%1: %2: %3</source>
        <translation>%1：%2：%3</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>the scene file %1 does not exist (looked for %2)</source>
        <translation>场景文件 %1 不存在（查找位置：%2）</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>the scene file %1 has changed since it was linked (SHA-256 now %2, linked %3)</source>
        <translation>场景文件 %1 自关联以来已更改（当前 SHA-256 为 %2，关联时为 %3）</translation>
    </message>
    <message>
        <location line="+8"/>
        <location line="+8"/>
        <location filename="../model/src/scene_mesh.cpp" line="+20"/>
        <source>the scene has no node named %1</source>
        <translation>场景中没有名为 %1 的节点</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>scene.cues, cue %1, node</source>
        <translation>scene.cues，第 %1 个提示，node</translation>
    </message>
    <message>
        <location filename="../model/src/scene_mesh.cpp" line="+8"/>
        <source>the node %1 and its children have more than %2 vertices</source>
        <translation>节点 %1 及其子节点的顶点超过 %2 个</translation>
    </message>
</context>
<context>
    <name>bs::Session</name>
    <message>
        <location filename="../model/src/session_input.cpp" line="+26"/>
        <source>%1: segments, segment %2 (&quot;%3&quot;)</source>
        <translation>%1：segments，第 %2 段（“%3”）</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>sample_hz: %1 s at %2 Hz is %3 via points, more than the %4 a segment may have; lower the rate or shorten it</source>
        <translation>sample_hz：%1 s、%2 Hz 共 %3 个途经点，超过一个段允许的 %4 个；请降低采样率或缩短时长</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>washout.recording: no vehicle recording is chosen</source>
        <translation>washout.recording：未选择车辆记录</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>sample_hz: %1 Hz is too few via points for motion of up to %2 Hz; give at least %3 Hz (%4 per period)</source>
        <translation>sample_hz：%1 Hz 的途经点对最高 %2 Hz 的运动来说太少；请至少设为 %3 Hz（每周期 %4 个）</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>duration_s: %1 s at %2 Hz is less than two via points; make it longer or raise sample_hz</source>
        <translation>duration_s：%1 s、%2 Hz 不足两个途经点；请延长时长或提高 sample_hz</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>generator.record: no ground motion record is chosen</source>
        <translation>generator.record：未选择地震动记录</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>%1: platform: %2</source>
        <translation>%1：平台：%2</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
</context>
<context>
    <name>bs::VehicleRecording</name>
    <message>
        <location filename="../model/src/vehicle_recording.cpp" line="+60"/>
        <source>%1: %2 lines of samples, more than the %3 a vehicle recording may hold</source>
        <translation>%1：有 %2 行采样，超过载具记录可容纳的 %3 行</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>%1, line %2: the header must be &quot;time_s,ax,ay,az,p,q,r&quot;, got &quot;%3&quot;</source>
        <translation>%1，第 %2 行：表头必须为“time_s,ax,ay,az,p,q,r”，实际为“%3”</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>%1, line %2: %3 values, expected 7 (time_s, ax, ay, az, p, q, r separated by &quot;%4&quot;)</source>
        <translation>%1，第 %2 行：有 %3 个值，应为 7 个（time_s、ax、ay、az、p、q、r，以“%4”分隔）</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>%1, line %2, column %3 (%4): &quot;%5&quot; is not a number</source>
        <translation>%1，第 %2 行，第 %3 列（%4）：“%5”不是数字</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>%1, line %2, column %3 (%4): %5 is beyond the bound %6</source>
        <translation>%1，第 %2 行，第 %3 列（%4）：%5 超出界限 %6</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>%1, line %2, column 1 (time_s): %3 s is not after the previous time, %4 s</source>
        <translation>%1，第 %2 行，第 1 列（time_s）：%3 s 不晚于前一个时间 %4 s</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1, line %2, column 1 (time_s): %3 s is more than %4 s after the first sample</source>
        <translation>%1，第 %2 行，第 1 列（time_s）：%3 s 比第一个采样晚了 %4 s 以上</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>%1: a vehicle recording needs at least 2 samples, the file has %2</source>
        <translation>%1：载具记录至少需要 2 个采样，该文件只有 %2 个</translation>
    </message>
</context>
<context>
    <name>bs::ViaPointModel</name>
    <message>
        <location filename="../model/src/via_point_model.cpp" line="+332"/>
        <source>Via point %1 is within the stroke of every cylinder.</source>
        <translation>途经点 %1 在每个电动缸的行程之内。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Cylinder %1 has no length at this pose.</source>
        <translation>在此位姿下，电动缸 %1 无法求得长度。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Cylinder %1 is %2 mm too long (%3 mm, stroke %4 mm).</source>
        <translation>电动缸 %1 过长 %2 mm（长度 %3 mm，行程 %4 mm）。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Cylinder %1 is %2 mm too short (%3 mm, stroke %4 mm).</source>
        <translation>电动缸 %1 过短 %2 mm（长度 %3 mm，行程 %4 mm）。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Via point %1 is out of reach. %2</source>
        <translation>途经点 %1 无法到达。%2</translation>
    </message>
    <message>
        <location filename="../model/src/cell_value.cpp" line="-70"/>
        <source>deg</source>
        <translation>°</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <location line="+100"/>
        <source>s</source>
        <translation>秒</translation>
    </message>
    <message>
        <location filename="../model/src/via_point_model.cpp" line="-113"/>
        <source>Pinned: the platform reaches via point %1 at %2 s. Clear the entry (or use Clear pin) to let the planner choose.</source>
        <translation>已固定：平台在 %2 秒到达途经点 %1。清空此项（或使用“清除固定”）即由规划器决定。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Chosen by the planner: via point %1 is reached at %2 s. Type a time %3 to pin it.</source>
        <translation>由规划器决定：在 %2 秒到达途经点 %1。输入时间（%3）即可固定。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Plan (F5) to see when via point %1 is reached. Type a time %2 to pin it.</source>
        <translation>规划（F5）后可看到何时到达途经点 %1。输入时间（%2）即可固定。</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>The platform stops at via point %1 and stays still for %2 s. Clear the entry to remove the hold.</source>
        <translation>平台在途经点 %1 停下并静止 %2 秒。清空此项即取消停留。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Type how long the platform stays still at via point %1, %2.</source>
        <translation>输入平台在途经点 %1 静止的时长，%2。</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>The least time from via point %1 to the next, not counting its hold, %2. Empty: no bound.</source>
        <translation>从途经点 %1 到下一个途经点的最短时间（不含停留），%2。留空：不限。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The most time from via point %1 to the next, not counting its hold, %2. Empty: no bound.</source>
        <translation>从途经点 %1 到下一个途经点的最长时间（不含停留），%2。留空：不限。</translation>
    </message>
    <message>
        <location line="+66"/>
        <source>L%1 no length</source>
        <translation>L%1 无解</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>L%1 %2 mm</source>
        <translation>L%1 %2 mm</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>y</source>
        <translation>y</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>z</source>
        <translation>z</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>roll</source>
        <translation>横滚</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>pitch</source>
        <translation>俯仰</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>yaw</source>
        <translation>偏航</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>OK</source>
        <translation>可达</translation>
    </message>
    <message>
        <location line="+91"/>
        <source>Arrival [s]</source>
        <translation>到达 [秒]</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Hold [s]</source>
        <translation>停留 [秒]</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Min interval [s]</source>
        <translation>最短间隔 [秒]</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Max interval [s]</source>
        <translation>最长间隔 [秒]</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Reach</source>
        <translation>可达性</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 [%2]</source>
        <translation>%1 [%2]</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>When the platform reaches the via point, seconds after the start: the planner&apos;s choice (grey) or a pin you type, %1 (pin icon)</source>
        <translation>平台到达该途经点的时间（从开始算起的秒数）：规划器的选择（灰色）或您输入的固定时间，%1（图钉图标）</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>How long the platform stays still at the via point, %1 (hold icon)</source>
        <translation>平台在该途经点静止的时长，%1（停留图标）</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The least time to the next via point, %1; empty for no bound</source>
        <translation>到下一个途经点的最短时间，%1；留空为不限</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The most time to the next via point, %1; empty for no bound</source>
        <translation>到下一个途经点的最长时间，%1；留空为不限</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Whether every cylinder can reach this via point within its stroke</source>
        <translation>每个电动缸能否在其行程内到达此途经点</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Length of cylinder %1 in millimetres</source>
        <translation>电动缸 %1 的长度（毫米）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Translation from the home position, base frame, in millimetres</source>
        <translation>相对初始位置的平移，基座坐标系，单位为毫米</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Rotation in degrees, R = Rz(yaw) Ry(pitch) Rx(roll)</source>
        <translation>旋转角（度），R = Rz(偏航) Ry(俯仰) Rx(横滚)</translation>
    </message>
</context>
<context>
    <name>bs::widgets::AssessDialog</name>
    <message>
        <location filename="../widgets/src/assess_dialog.cpp" line="+81"/>
        <source>Assess balance</source>
        <translation>平衡评估</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Browse…</source>
        <translation>浏览…</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>&amp;Recording:</source>
        <translation>记录(&amp;R)：</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>Choose the recording to assess</source>
        <translation>选择要评估的记录</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A recording (.tsv or .csv)</source>
        <translation>记录文件（.tsv 或 .csv）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Compare with:</source>
        <translation>对比(&amp;C)：</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>Choose the recording to compare with</source>
        <translation>选择用于对比的记录</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Optional: a second recording, e.g. after training</source>
        <translation>可选：第二个记录，例如训练之后的</translation>
    </message>
    <message>
        <location line="+6"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Whole recording</source>
        <translation>整个记录(&amp;W)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>to</source>
        <translation>至</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;From:</source>
        <translation>从(&amp;F)：</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Phase:</source>
        <translation>阶段(&amp;P)：</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>&amp;Save report…</source>
        <translation>保存报告(&amp;S)…</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>Recordings (*.tsv *.csv *.txt);;All files (*)</source>
        <translation>记录文件 (*.tsv *.csv *.txt);;所有文件 (*)</translation>
    </message>
    <message>
        <location line="+51"/>
        <source>Choose a recording to assess.</source>
        <translation>请选择要评估的记录。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Reading %1…</source>
        <translation>正在读取 %1…</translation>
    </message>
    <message>
        <location line="+47"/>
        <source>%1 compared with %2.</source>
        <translation>%1 与 %2 对比。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1: %2 samples over %3 s after preparation.</source>
        <translation>%1：预处理后共 %2 个样本，时长 %3 s。</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>%1 (%2 s to %3 s)</source>
        <translation>%1（%2 s 至 %3 s）</translation>
    </message>
    <message>
        <location line="+52"/>
        <source>Measure</source>
        <translation>指标</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Change</source>
        <translation>变化</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>Save assessment report</source>
        <translation>保存评估报告</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>PDF documents (*.pdf)</source>
        <translation>PDF 文档 (*.pdf)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>There is no assessment to save.</source>
        <translation>没有可保存的评估。</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Saved the report to %1.</source>
        <translation>报告已保存到 %1。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1: the report could not be written</source>
        <translation>%1：无法写出报告</translation>
    </message>
</context>
<context>
    <name>bs::widgets::BoundaryDialog</name>
    <message>
        <location filename="../widgets/src/boundary_dialog.cpp" line="+15"/>
        <source>Start and end conditions</source>
        <translation>起止条件</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Velocity and acceleration of each cylinder when the motion starts and ends. Zero means the platform starts and ends at rest.</source>
        <translation>运动开始和结束时每个电动缸的速度与加速度。为零表示平台静止起步、静止结束。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Start velocity [mm/s]</source>
        <translation>起始速度 [mm/s]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>End velocity [mm/s]</source>
        <translation>结束速度 [mm/s]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Start acceleration [mm/s²]</source>
        <translation>起始加速度 [mm/s²]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>End acceleration [mm/s²]</source>
        <translation>结束加速度 [mm/s²]</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>L%1</source>
        <translation>L%1</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>&amp;At rest</source>
        <translation>静止(&amp;A)</translation>
    </message>
</context>
<context>
    <name>bs::widgets::Export</name>
    <message numerus="yes">
        <location filename="../widgets/src/motion_exporter.cpp" line="+47"/>
        <source>Wrote %n samples at %1 Hz to %2.</source>
        <translation>
            <numerusform>已将 %n 个样本（%1 Hz）写入 %2。</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>bs::widgets::ExportDialog</name>
    <message>
        <location filename="../widgets/src/export_dialog.cpp" line="+55"/>
        <location line="+98"/>
        <source>Export motion</source>
        <translation>导出运动</translation>
    </message>
    <message>
        <location line="-96"/>
        <source>Motion file for the platform controller (.motion.json)</source>
        <translation>平台控制器使用的运动文件（.motion.json）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Table of cylinder lengths (.csv)</source>
        <translation>电动缸长度表（.csv）</translation>
    </message>
    <message>
        <location line="+6"/>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <location line="-5"/>
        <source>VR scene with the platform animation, binary glTF (.glb)</source>
        <translation>带平台动画的 VR 场景，二进制 glTF（.glb）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>VR scene with the platform animation, text glTF (.gltf)</source>
        <translation>带平台动画的 VR 场景，文本 glTF（.gltf）</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Samples per second in the file: %1 to %2.</source>
        <translation>文件中每秒的样本数：%1 到 %2。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>motion</source>
        <translation>motion</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Browse…</source>
        <translation>浏览…</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>No VR scene is linked to this project, so the glTF export is not available.</source>
        <translation>此项目未关联 VR 场景，因此无法导出 glTF。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Export</source>
        <translation>导出</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Format:</source>
        <translation>格式(&amp;F)：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sample &amp;rate:</source>
        <translation>采样率(&amp;R)：</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Save &amp;to:</source>
        <translation>保存到(&amp;T)：</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Scene:</source>
        <translation>场景：</translation>
    </message>
    <message>
        <location line="+51"/>
        <source>glTF binary (*.glb)</source>
        <translation>glTF 二进制文件 (*.glb)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>glTF (*.gltf)</source>
        <translation>glTF 文本文件 (*.gltf)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CSV files (*.csv)</source>
        <translation>CSV 文件 (*.csv)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Motion files (*.json)</source>
        <translation>运动文件 (*.json)</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Choose the file to write.</source>
        <translation>请选择要写入的文件。</translation>
    </message>
</context>
<context>
    <name>bs::widgets::MainWindow</name>
    <message>
        <location filename="../widgets/src/main_window.cpp" line="+143"/>
        <source>Planning…</source>
        <translation>正在规划…</translation>
    </message>
    <message>
        <location line="+53"/>
        <source>&amp;Open…</source>
        <translation>打开(&amp;O)…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Save</source>
        <translation>保存(&amp;S)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save &amp;as…</source>
        <translation>另存为(&amp;A)…</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&amp;Import via points from CSV…</source>
        <translation>从 CSV 导入途经点(&amp;I)…</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Export charts as &amp;PNG…</source>
        <translation>将图表导出为 PNG(&amp;P)…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export curves as &amp;CSV…</source>
        <translation>将曲线导出为 CSV(&amp;C)…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Export motion…</source>
        <translation>导出运动(&amp;E)…</translation>
    </message>
    <message>
        <location line="+1246"/>
        <source>Nothing to export yet: plan the motion first (F5).</source>
        <translation>尚无可导出的内容：请先规划运动（F5）。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The plan is out of date: the document changed after it was made. Plan again (F5) before exporting.</source>
        <translation>规划已过期：生成规划后文档已更改。请在导出前重新规划（F5）。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The plan breaks a limit: only a plan within every limit can be exported.</source>
        <translation>规划超出限值：只能导出满足每一项限值的规划。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The document could not be planned: there is no plan to export.</source>
        <translation>无法规划该文档：没有可导出的规划。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>An export is running.</source>
        <translation>正在导出。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Write the planned motion for the platform controller or the VR scene</source>
        <translation>为平台控制器或 VR 场景写出规划好的运动</translation>
    </message>
    <message>
        <location line="-1258"/>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <location line="-117"/>
        <source>Autosave failed: %1</source>
        <translation>自动保存失败：%1</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Removed the scene cues of the deleted via points: %1</source>
        <translation>已删除被删途经点上的场景提示：%1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The scene cues are back: %1</source>
        <translation>场景提示已恢复：%1</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Searching for the shortest feasible time…</source>
        <translation>正在搜索最短可行时长…</translation>
    </message>
    <message>
        <location line="+67"/>
        <source>Import &amp;recording…</source>
        <translation>导入记录(&amp;R)…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Make a project from a recording of the trainee&apos;s movement (active mode)</source>
        <translation>由受训者运动的记录生成项目（主动模式）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Assess balance…</source>
        <translation>平衡评估(&amp;A)…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Sway measures of a recording&apos;s centre of gravity, or of two side by side</source>
        <translation>记录中重心的摆动指标，或两个记录并列对比</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Undo</source>
        <translation>撤销(&amp;U)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Redo</source>
        <translation>重做(&amp;R)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Platform…</source>
        <translation>平台(&amp;P)…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Start and end conditions…</source>
        <translation>起止条件(&amp;S)…</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Link the VR scene, choose its platform node and tie cues to via points</source>
        <translation>关联 VR 场景，选择其平台节点，并将提示关联到途经点</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pre&amp;ferences…</source>
        <translation>首选项(&amp;F)…</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+277"/>
        <source>&amp;Plan</source>
        <translation>规划(&amp;P)</translation>
    </message>
    <message>
        <location line="-276"/>
        <source>Plan the motion (F5)</source>
        <translation>规划运动（F5）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Cancel planning</source>
        <translation>取消规划(&amp;C)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Plan &amp;automatically after each change</source>
        <translation>每次更改后自动规划(&amp;A)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Show the &amp;equal baseline</source>
        <translation>显示等间隔基准(&amp;E)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Overlay the ordinary spline with equal intervals (dashed)</source>
        <translation>叠加显示等间隔的普通样条（虚线）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show the &amp;whole motion</source>
        <translation>显示完整运动(&amp;W)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;About Balance Studio</source>
        <translation>关于 Balance Studio(&amp;A)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Use the smallest feasible total time</source>
        <translation>使用最小可行总时长</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Find the shortest feasible time</source>
        <translation>查找最短可行时长(&amp;F)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Search, by planning, for the least total time with a plan within every limit; T_min only bounds the velocity</source>
        <translation>通过规划搜索满足每一项限值的最短总时长；T_min 只是速度的下界</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>Selected segment</source>
        <translation>所选片段</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Via points</source>
        <translation>途经点</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Platform</source>
        <translation>平台</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Time policy</source>
        <translation>时间策略</translation>
    </message>
    <message>
        <location line="+50"/>
        <source>&amp;Reload</source>
        <translation>重新载入(&amp;R)</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>3D view</source>
        <translation>三维视图</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;3D view</source>
        <translation>三维视图(&amp;3)</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Undo history</source>
        <translation>撤销历史</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&lt;opened&gt;</source>
        <translation>&lt;打开时&gt;</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Undo &amp;history</source>
        <translation>撤销历史(&amp;H)</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;New from preset</source>
        <translation>从预设新建(&amp;N)</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Open &amp;recent</source>
        <translation>最近打开(&amp;R)</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>&amp;Edit</source>
        <translation>编辑(&amp;E)</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>&amp;Session</source>
        <translation>会话(&amp;S)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Add segment</source>
        <translation>添加片段(&amp;A)</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Too&amp;ls</source>
        <translation>工具(&amp;L)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>About &amp;Qt</source>
        <translation>关于 Qt(&amp;Q)</translation>
    </message>
    <message>
        <location line="+79"/>
        <location line="+30"/>
        <source>Balance Studio</source>
        <translation>Balance Studio</translation>
    </message>
    <message>
        <location line="-29"/>
        <source>A motion export is still running. Stop it and close the window?</source>
        <translation>运动导出仍在进行。要停止导出并关闭窗口吗？</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>The project “%1” has changes that are not saved.</source>
        <translation>项目“%1”有未保存的更改。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Do you want to save them first?</source>
        <translation>是否先保存这些更改？</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>New project</source>
        <translation>新建项目</translation>
    </message>
    <message>
        <location line="+90"/>
        <location line="+6"/>
        <location line="+162"/>
        <source>Open project</source>
        <translation>打开项目</translation>
    </message>
    <message>
        <location line="-167"/>
        <source>Balance Studio projects (*.json);;All files (*)</source>
        <translation>Balance Studio 项目 (*.json);;所有文件 (*)</translation>
    </message>
    <message>
        <location line="+16"/>
        <location line="+11"/>
        <location line="+8"/>
        <location line="+881"/>
        <source>Save project</source>
        <translation>保存项目</translation>
    </message>
    <message>
        <location line="-895"/>
        <source>Saved %1</source>
        <translation>已保存 %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Balance Studio projects (*.json)</source>
        <translation>Balance Studio 项目 (*.json)</translation>
    </message>
    <message>
        <location line="+21"/>
        <location line="+6"/>
        <source>Import via points</source>
        <translation>导入途经点</translation>
    </message>
    <message>
        <location line="-5"/>
        <source>Comma- or tab-separated values (*.csv *.tsv *.txt);;All files (*)</source>
        <translation>逗号或制表符分隔值 (*.csv *.tsv *.txt);;所有文件 (*)</translation>
    </message>
    <message>
        <location line="+10"/>
        <location line="+6"/>
        <source>Export charts</source>
        <translation>导出图表</translation>
    </message>
    <message>
        <location line="-5"/>
        <source>PNG images (*.png)</source>
        <translation>PNG 图像 (*.png)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>There is no plan to export yet.</source>
        <translation>还没有可导出的规划。</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+6"/>
        <source>Export curves</source>
        <translation>导出曲线</translation>
    </message>
    <message>
        <location line="-6"/>
        <source>CSV files (*.csv)</source>
        <translation>CSV 文件 (*.csv)</translation>
    </message>
    <message>
        <location line="+56"/>
        <source>About Balance Studio</source>
        <translation>关于 Balance Studio</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;h3&gt;Balance Studio %1&lt;/h3&gt;&lt;p&gt;Authoring of optimal-jerk motion scripts for the G-Balance gait and balance trainer, a Stewart platform with six electric cylinders.&lt;/p&gt;&lt;p&gt;The planner follows the optimal-jerk method of the G-Balance paper and checks every limit exactly.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Balance Studio %1&lt;/h3&gt;&lt;p&gt;为 G-Balance 步态与平衡训练机器人编写加加速度最优的运动脚本。G-Balance 是一个由六个电动缸驱动的 Stewart 平台。&lt;/p&gt;&lt;p&gt;规划器遵循 G-Balance 论文中的加加速度最优方法，并精确校验每一项限值。&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>&amp;%1 %2</source>
        <translation>&amp;%1 %2</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>No recent projects</source>
        <translation>没有最近的项目</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Clear the list</source>
        <translation>清空列表(&amp;C)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>%1[*] — Balance Studio</source>
        <translation>%1[*] — Balance Studio</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>No VR scene linked</source>
        <translation>未关联 VR 场景</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Scene: %1, platform node %2</source>
        <translation>场景：%1，平台节点 %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>, cues: %1</source>
        <translation>，提示：%1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1
⚠ The scene link is broken: %2</source>
        <translation>%1
⚠ 场景链接已失效：%2</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>custom geometry</source>
        <translation>自定义几何参数</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;Stroke %2–%3 mm, velocity limit %4 mm/s, acceleration limit %5 mm/s², minimum speed %6 mm/s</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;行程 %2–%3 mm，速度上限 %4 mm/s，加速度上限 %5 mm/s²，最低速度 %6 mm/s</translation>
    </message>
    <message numerus="yes">
        <location line="+9"/>
        <source>All %n via points are within reach.</source>
        <translation>
            <numerusform>全部 %n 个途经点均可到达。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+63"/>
        <location line="+335"/>
        <source>Out of date: the document as it is now cannot be planned (the message above says why).</source>
        <translation>已过期：当前文档无法规划（原因见上方消息）。</translation>
    </message>
    <message>
        <location line="-332"/>
        <source>Not planned</source>
        <translation>未规划</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>The shortest feasible time is searched for a single script; a session&apos;s segments are timed by their own parameters.</source>
        <translation>最短可行时间只针对单个脚本搜索；会话的各片段由其自身参数定时。</translation>
    </message>
    <message>
        <location line="+110"/>
        <source>No platform pose was found for the planned lengths at t = %1 s: the pose charts and the 3D view show none.</source>
        <translation>在 t = %1 秒处找不到与规划长度对应的平台位姿：位姿图和三维视图不显示位姿。</translation>
    </message>
    <message>
        <location line="+108"/>
        <source>An out-of-date plan was dropped.</source>
        <translation>已丢弃一个过时的规划。</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Planning cancelled.</source>
        <translation>已取消规划。</translation>
    </message>
    <message>
        <location line="+198"/>
        <source>Export failed: %1</source>
        <translation>导出失败：%1</translation>
    </message>
    <message>
        <location line="+59"/>
        <source>Recover unsaved work</source>
        <translation>恢复未保存的工作</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Recovered “%1” as it was at %2. It is not saved yet.</source>
        <translation>已恢复“%1”在 %2 时的状态。它尚未保存。</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>“%1” was deleted or renamed by another program. Save writes it again.</source>
        <translation>“%1”已被其他程序删除或重命名。保存时会重新写入该文件。</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+17"/>
        <location line="+24"/>
        <source>&amp;Dismiss</source>
        <translation>关闭提示(&amp;D)</translation>
    </message>
    <message>
        <location line="-32"/>
        <source>“%1” was changed by another program and has been reloaded.</source>
        <translation>“%1”已被其他程序修改，已重新载入。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>“%1” was changed by another program and cannot be read now: %2</source>
        <translation>“%1”已被其他程序修改，目前无法读取：%2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>“%1” was changed by another program. Reload it to see that version (the changes made here are lost), or keep your changes (saving then asks before writing over the other version).</source>
        <translation>“%1”已被其他程序修改。可以重新载入以查看该版本（此处所做的更改将丢失），也可以保留您的更改（之后保存时会先询问是否覆盖另一版本）。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Keep my &amp;changes</source>
        <translation>保留我的更改(&amp;C)</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>“%1” cannot be reloaded: %2</source>
        <translation>无法重新载入“%1”：%2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Reloaded %1.</source>
        <translation>已重新载入 %1。</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>“%1” was changed by another program after it was opened here.</source>
        <translation>“%1”在此处打开后已被其他程序修改。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Save over it? The other program&apos;s changes are lost.</source>
        <translation>要覆盖它吗？其他程序所做的更改将丢失。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Save over it</source>
        <translation>覆盖保存(&amp;S)</translation>
    </message>
    <message>
        <location line="-363"/>
        <source>Cancelled</source>
        <translation>已取消</translation>
    </message>
    <message>
        <location line="-1085"/>
        <source>&amp;VR scene…</source>
        <translation>VR 场景(&amp;V)…</translation>
    </message>
    <message>
        <location line="+104"/>
        <source>Ed&amp;it…</source>
        <translation>编辑(&amp;I)…</translation>
    </message>
    <message>
        <location line="+204"/>
        <source>Toolbar</source>
        <translation>工具栏</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>&amp;Toolbar</source>
        <translation>工具栏(&amp;T)</translation>
    </message>
    <message>
        <location line="+445"/>
        <source>⚠ Via point %1 is out of reach (%2). Hover over its row for details.</source>
        <translation>⚠ 途经点 %1 无法到达（%2）。将鼠标悬停在该行上可查看详情。</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>⚠ %n via points are out of reach, the first is via point %1 (%2). Hover over a row for details.</source>
        <translation>
            <numerusform>⚠ %n 个途经点无法到达，第一个是途经点 %1（%2）。将鼠标悬停在行上可查看详情。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+74"/>
        <source>The shortest feasible time is searched for a fixed total time; choose the fixed or the equal-intervals policy first.</source>
        <translation>最短可行时长针对固定总时长进行搜索；请先选择固定总时长或等间隔策略。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The shortest feasible time is unknown while via points are out of reach.</source>
        <translation>途经点超出可达范围时，最短可行时长未知。</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>The plan on display is out of date.</source>
        <translation>显示的规划已过期。</translation>
    </message>
    <message>
        <location line="+101"/>
        <source>Out of date: the document changed after this plan was made. Plan again (F5) to update it.</source>
        <translation>已过期：生成此规划后文档已更改。请重新规划（F5）以更新。</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>%1: step %2</source>
        <translation>%1：第 %2 步</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>A search for an older version of the document was dropped.</source>
        <translation>已丢弃针对旧版文档的搜索。</translation>
    </message>
    <message>
        <location line="+12"/>
        <location line="+5"/>
        <source>Set T = %1 s</source>
        <translation>设 T = %1 s</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>The shortest feasible total time found is %1 s; the velocity bound T_min is %2 s.</source>
        <translation>找到的最短可行总时长为 %1 s；速度下界 T_min 为 %2 s。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Shortest feasible time found: %1 s.</source>
        <translation>已找到最短可行时长：%1 s。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Search cancelled: no time is offered.</source>
        <translation>搜索已取消：不提供时长。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>No total time with a plan within every limit was found.</source>
        <translation>未找到能使规划满足每一项限值的总时长。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No feasible total time found.</source>
        <translation>未找到可行总时长。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Not searched.</source>
        <translation>未搜索。</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Out of date: planning was cancelled, and the document changed after this plan was made.</source>
        <translation>已过期：规划已取消，且生成此规划后文档已更改。</translation>
    </message>
    <message>
        <location line="+63"/>
        <source>Planned in %1 ms (%2).</source>
        <translation>规划完成，用时 %1 ms（%2）。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Use T = %1 s</source>
        <translation>使用 T = %1 s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Use the smallest feasible total time (%1 s)</source>
        <translation>使用最小可行总时长（%1 s）</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>No plan within the limits.</source>
        <translation>无法在限值内完成规划。</translation>
    </message>
    <message>
        <location line="-323"/>
        <location line="+329"/>
        <source>Not planned.</source>
        <translation>未规划。</translation>
    </message>
    <message>
        <location line="+101"/>
        <source>%1, platform node “%2”</source>
        <translation>%1，平台节点“%2”</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Export failed</source>
        <translation>导出失败</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Exporting to %1…</source>
        <translation>正在导出到 %1…</translation>
    </message>
</context>
<context>
    <name>bs::widgets::PlanCharts</name>
    <message>
        <location filename="../widgets/src/plan_charts.cpp" line="+179"/>
        <location line="+2"/>
        <source>Position</source>
        <translation>位置</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>Velocity</source>
        <translation>速度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Acceleration</source>
        <translation>加速度</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+5"/>
        <source>Jerk</source>
        <translation>加加速度</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>Orientation</source>
        <translation>姿态</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+1"/>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>mm/s</source>
        <translation>mm/s</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>mm/s²</source>
        <translation>mm/s²</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>mm/s³</source>
        <translation>mm/s³</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>deg</source>
        <translation>°</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+1"/>
        <source>Pos.</source>
        <translation>位置</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>Vel.</source>
        <translation>速度</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Accel.</source>
        <translation>加速度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Orient.</source>
        <translation>姿态</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Time [s]</source>
        <translation>时间 [s]</translation>
    </message>
    <message>
        <location line="+209"/>
        <source>Planning: the curves appear with the solver&apos;s first step.</source>
        <translation>正在规划：求解器完成第一步后即显示曲线。</translation>
    </message>
    <message>
        <location line="+593"/>
        <location line="+1"/>
        <source>%1 [%2]</source>
        <translation>%1 [%2]</translation>
    </message>
    <message>
        <location line="-788"/>
        <source>L%1 equal</source>
        <translation>L%1 等间隔</translation>
    </message>
    <message>
        <location line="-73"/>
        <source>Cylinders</source>
        <translation>电动缸</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Platform pose</source>
        <translation>平台位姿</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>No pose yet: the platform&apos;s pose follows the plan shortly.</source>
        <translation>尚无位姿：平台位姿将在规划后随即算出。</translation>
    </message>
    <message>
        <location line="+67"/>
        <source>L%1</source>
        <translation>L%1</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>Drag to zoom in time, wheel to zoom, Shift+drag or the middle button to pan, double-click to show everything</source>
        <translation>拖动可在时间轴上放大，滚轮缩放，Shift+拖动或按住中键平移，双击显示全部</translation>
    </message>
    <message>
        <location line="+142"/>
        <source>No plan yet: press F5 to plan.</source>
        <translation>尚无规划：按 F5 开始规划。</translation>
    </message>
    <message>
        <location line="+60"/>
        <source>Planning: the curves show the solver&apos;s current step.</source>
        <translation>正在规划：曲线显示求解器的当前步骤。</translation>
    </message>
    <message>
        <location line="+201"/>
        <source>Velocity limit</source>
        <translation>速度上限</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Acceleration limit</source>
        <translation>加速度上限</translation>
    </message>
    <message>
        <location line="+373"/>
        <source>t = %1 s, %2 [%3]: %4</source>
        <translation>t = %1 s，%2 [%3]：%4</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>t = %1 s: no pose yet</source>
        <translation>t = %1 s：尚无位姿</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>t = %1 s: no platform pose has the lengths there</source>
        <translation>t = %1 s：没有平台位姿具有此处的缸长</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>t = %1 s, position [mm]: %2, orientation [deg]: %3</source>
        <translation>t = %1 s，位置 [mm]：%2，姿态 [°]：%3</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>%1: cannot write the image</source>
        <translation>%1：无法写入图像</translation>
    </message>
</context>
<context>
    <name>bs::widgets::PlanningRunner</name>
    <message>
        <location filename="../widgets/src/planning_runner.cpp" line="+32"/>
        <source>The planner stopped with an internal error: %1</source>
        <translation>规划器因内部错误而停止：%1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The planner stopped with an unknown internal error.</source>
        <translation>规划器因未知内部错误而停止。</translation>
    </message>
</context>
<context>
    <name>bs::widgets::PlatformDialog</name>
    <message>
        <location filename="../widgets/src/platform_dialog.cpp" line="+51"/>
        <location line="+89"/>
        <source>Platform</source>
        <translation>平台</translation>
    </message>
    <message>
        <location line="-83"/>
        <source>&amp;Load preset</source>
        <translation>载入预设(&amp;L)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Replace every value below with the preset&apos;s</source>
        <translation>用预设中的值替换下方所有数值</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Preset:</source>
        <translation>预设：</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Geometry</source>
        <translation>几何参数</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Base x [mm]</source>
        <translation>基座 x [mm]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Base y [mm]</source>
        <translation>基座 y [mm]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Base z [mm]</source>
        <translation>基座 z [mm]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Platform x [mm]</source>
        <translation>平台 x [mm]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Platform y [mm]</source>
        <translation>平台 y [mm]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Platform z [mm]</source>
        <translation>平台 z [mm]</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Cylinder %1</source>
        <translation>电动缸 %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Base hinges B_i in the base frame, platform hinges P&apos;_i in the platform frame</source>
        <translation>基座铰点 B_i 位于基座坐标系，平台铰点 P&apos;_i 位于平台坐标系</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+10"/>
        <location line="+1"/>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <location line="-10"/>
        <source>Height of the platform origin above the base origin at home</source>
        <translation>处于初始位置时，平台原点高出基座原点的高度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Home height:</source>
        <translation>初始高度(&amp;H)：</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Cylinders</source>
        <translation>电动缸</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>to</source>
        <translation>至</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stroke:</source>
        <translation>行程：</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The &amp;same limits for all six cylinders</source>
        <translation>六个电动缸使用相同的限值(&amp;S)</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+2"/>
        <source> mm/s</source>
        <translation> mm/s</translation>
    </message>
    <message>
        <location line="-1"/>
        <source> mm/s²</source>
        <translation> mm/s²</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Velocity limit:</source>
        <translation>速度上限(&amp;V)：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Acceleration limit:</source>
        <translation>加速度上限(&amp;A)：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Minimum speed:</source>
        <translation>最低速度(&amp;M)：</translation>
    </message>
    <message>
        <location line="+2"/>
        <source> %</source>
        <translation> %</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Plans use at most this share of every velocity and acceleration limit, 1 to 100 %, to keep headroom for the controller</source>
        <translation>规划最多使用每项速度和加速度限值的这一比例（1 到 100 %），为控制器留出余量</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Limit margin:</source>
        <translation>限值余量(&amp;L)：</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Velocity [mm/s]</source>
        <translation>速度上限 [mm/s]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Acceleration [mm/s²]</source>
        <translation>加速度上限 [mm/s²]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Minimum speed [mm/s]</source>
        <translation>最低速度 [mm/s]</translation>
    </message>
    <message>
        <location line="+111"/>
        <source>The shortest cylinder length must be below the longest.</source>
        <translation>电动缸的最短长度必须小于最长长度。</translation>
    </message>
</context>
<context>
    <name>bs::widgets::PlatformView</name>
    <message>
        <location filename="../widgets/src/platform_view.cpp" line="+114"/>
        <source>Front</source>
        <translation>前视</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Side</source>
        <translation>侧视</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Top</source>
        <translation>俯视</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>3D</source>
        <translation>三维</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reset view</source>
        <translation>重置视图</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The platform from the front, facing the trainee</source>
        <translation>从前方看平台，面向训练者</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The platform from the trainee&apos;s right</source>
        <translation>从训练者右侧看平台</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The platform from above, forward up</source>
        <translation>从上方看平台，前方朝上</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The platform from the front left, above</source>
        <translation>从左前上方看平台</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Back to the default view and distance (or double-click the view)</source>
        <translation>恢复默认视角和距离（或双击视图）</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Drag to turn the view, scroll to zoom, double-click to reset</source>
        <translation>拖动旋转视图，滚动缩放，双击重置</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>3D view needs OpenGL, which this display does not offer.</source>
        <translation>三维视图需要 OpenGL，而此显示环境不提供。</translation>
    </message>
    <message>
        <location line="+141"/>
        <source>Scene %1 shown on the platform</source>
        <translation>场景 %1 已显示在平台上</translation>
    </message>
    <message>
        <location line="+281"/>
        <source>t = %1 s  x %2 y %3 z %4 mm  roll %5 pitch %6 yaw %7 deg</source>
        <translation>t = %1 秒  x %2 y %3 z %4 毫米  横滚 %5 俯仰 %6 偏航 %7 度</translation>
    </message>
</context>
<context>
    <name>bs::widgets::PreferencesDialog</name>
    <message>
        <location filename="../widgets/src/preferences_dialog.cpp" line="+18"/>
        <source>Preferences</source>
        <translation>首选项</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Plan again automatically after each change</source>
        <translation>每次更改后自动重新规划(&amp;P)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source> ms</source>
        <translation> ms</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>How long after the last change the plan starts</source>
        <translation>最后一次更改后等待多久再开始规划</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Wait before planning:</source>
        <translation>规划前等待(&amp;W)：</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+5"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>CSV export &amp;sample step:</source>
        <translation>CSV 导出采样步长(&amp;S)：</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>How long after a change a copy of the document goes to its recovery file; your own file is written only when you save</source>
        <translation>更改后多久将文档副本写入其恢复文件；您自己的文件只在保存时写入</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Autosave after a change:</source>
        <translation>更改后自动保存(&amp;A)：</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Same as the system</source>
        <translation>跟随系统</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Language:</source>
        <translation>语言(&amp;L)：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A new language takes effect the next time Balance Studio starts.</source>
        <translation>新语言将在下次启动 Balance Studio 时生效。</translation>
    </message>
</context>
<context>
    <name>bs::widgets::RecordingImportDialog</name>
    <message>
        <location filename="../widgets/src/recording_import_dialog.cpp" line="+34"/>
        <location line="+74"/>
        <source>Import recording</source>
        <translation>导入记录</translation>
    </message>
    <message>
        <location line="-71"/>
        <source>The trainee&apos;s centre of gravity (eq. (24)-(25)) and trunk tilt become via points, one every interval, pinned at the recording&apos;s times.</source>
        <translation>受训者的重心（式 (24)-(25)）和躯干倾斜变为途经点，每个间隔一个，固定在记录中的时间。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>A recording (.tsv or .csv)</source>
        <translation>记录文件（.tsv 或 .csv）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Browse…</source>
        <translation>浏览…</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Recording:</source>
        <translation>记录(&amp;R)：</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Platform:</source>
        <translation>平台(&amp;P)：</translation>
    </message>
    <message>
        <location line="+5"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Via point i&amp;nterval:</source>
        <translation>途经点间隔(&amp;N)：</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Ti&amp;lt gain:</source>
        <translation>倾斜增益(&amp;L)：</translation>
    </message>
    <message>
        <location line="-12"/>
        <source>The paper&apos;s (thigh 0.39, calf 0.42)</source>
        <translation>论文中的（大腿 0.39，小腿 0.42）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>De Leva 1996 (thigh 0.4095, calf 0.4459)</source>
        <translation>De Leva 1996（大腿 0.4095，小腿 0.4459）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Segment &amp;fractions:</source>
        <translation>节段比例(&amp;F)：</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&amp;Translation gain:</source>
        <translation>平移增益(&amp;T)：</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+91"/>
        <source>Choose a recording.</source>
        <translation>请选择一个记录。</translation>
    </message>
    <message>
        <location line="-86"/>
        <source>&amp;Import</source>
        <translation>导入(&amp;I)</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>Recordings (*.tsv *.csv *.txt);;All files (*)</source>
        <translation>记录文件 (*.tsv *.csv *.txt);;所有文件 (*)</translation>
    </message>
    <message>
        <location line="+63"/>
        <source>Reading %1…</source>
        <translation>正在读取 %1…</translation>
    </message>
    <message numerus="yes">
        <location line="+19"/>
        <source>%n via points over %1 s.</source>
        <translation>
            <numerusform>%n 个途经点，时长 %1 s。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Every pose is within the platform&apos;s reach.</source>
        <translation>所有位姿都在平台可达范围内。</translation>
    </message>
    <message numerus="yes">
        <location line="+3"/>
        <source>%n via points are pulled in to stay within the stroke.</source>
        <translation>
            <numerusform>%n 个途经点被拉回以保持在行程之内。</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>bs::widgets::RecoveryDialog</name>
    <message>
        <location filename="../widgets/src/recovery_dialog.cpp" line="+18"/>
        <source>Recover unsaved work</source>
        <translation>恢复未保存的工作</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Balance Studio was not closed properly. These documents have changes that were not saved:</source>
        <translation>Balance Studio 上次未正常关闭。以下文档有尚未保存的更改：</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Document</source>
        <translation>文档</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Last changed</source>
        <translation>最后更改</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>File</source>
        <translation>文件</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>not saved yet</source>
        <translation>尚未保存</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>cannot be read</source>
        <translation>无法读取</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Recovered documents open marked as modified; their files are not changed until you save them. The unchecked ones are discarded.</source>
        <translation>恢复的文档打开后标记为已修改；在您保存之前，其文件不会被更改。未勾选的文档将被丢弃。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Recover</source>
        <translation>恢复(&amp;R)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Discard all</source>
        <translation>全部丢弃(&amp;D)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Decide &amp;later</source>
        <translation>稍后决定(&amp;L)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Keep the recovered documents until the next start</source>
        <translation>保留这些可恢复的文档，直到下次启动</translation>
    </message>
</context>
<context>
    <name>bs::widgets::SceneDialog</name>
    <message>
        <location filename="../widgets/src/scene_dialog.cpp" line="+51"/>
        <source>VR scene</source>
        <translation>VR 场景</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The VR scene the trainee sees while the platform moves. Choose the node that stands for the platform and tie cues (scene events) to via points.</source>
        <translation>训练者在平台运动时看到的 VR 场景。请选择代表平台的节点，并将提示（场景事件）关联到途经点。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>No VR scene linked</source>
        <translation>未关联 VR 场景</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Browse…</source>
        <translation>浏览(&amp;B)…</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Scene &amp;file:</source>
        <translation>场景文件(&amp;F)：</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>SHA-256:</source>
        <translation>SHA-256：</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The scene node that moves with the platform</source>
        <translation>随平台一起运动的场景节点</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Platform node:</source>
        <translation>平台节点(&amp;P)：</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Cues:</source>
        <translation>提示：</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Name</source>
        <translation>名称</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Via point</source>
        <translation>途经点</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Node</source>
        <translation>节点</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Time [s]</source>
        <translation>时间 [秒]</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Add cue</source>
        <translation>添加提示(&amp;A)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Re&amp;move cue</source>
        <translation>移除提示(&amp;M)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&amp;Remove scene link</source>
        <translation>移除场景关联(&amp;R)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Unlink the scene from the project (when you press OK)</source>
        <translation>取消项目与场景的关联（按“确定”后生效）</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>cue %1</source>
        <translation>提示 %1</translation>
    </message>
    <message>
        <location line="+99"/>
        <source>The via point the cue fires at (1 to %1)</source>
        <translation>提示触发时所在的途经点（1 到 %1）</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>on arrival</source>
        <translation>到达时</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A time after the start the cue fires at (0 to %1 s), instead of on arrival at its via point</source>
        <translation>提示在开始后触发的时间（0 到 %1 秒），代替到达途经点时触发</translation>
    </message>
    <message>
        <location line="+76"/>
        <source>The scene file cannot be read.</source>
        <translation>无法读取场景文件。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Choose the node that stands for the platform.</source>
        <translation>请选择代表平台的节点。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The scene has no node named “%1”: choose the platform node.</source>
        <translation>场景中没有名为“%1”的节点：请选择平台节点。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Cue %1 has no name.</source>
        <translation>提示 %1 没有名称。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cue %1 (“%2”): the scene has no node named “%3”.</source>
        <translation>提示 %1（“%2”）：场景中没有名为“%3”的节点。</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>glTF, GLB, FBX and OBJ scenes (%1)</source>
        <translation>glTF、GLB、FBX 和 OBJ 场景 (%1)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>All scenes Assimp reads (%1)</source>
        <translation>Assimp 可读取的所有场景 (%1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>All files (*)</source>
        <translation>所有文件 (*)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Choose the VR scene</source>
        <translation>选择 VR 场景</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>(none)</source>
        <translation>（无）</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 (not in the scene)</source>
        <translation>%1（不在场景中）</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>No scene: OK removes the link to %1.</source>
        <translation>无场景：按“确定”将移除与 %1 的关联。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No VR scene linked.</source>
        <translation>未关联 VR 场景。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Unknown: the file cannot be read.</source>
        <translation>未知：无法读取该文件。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Not recorded: OK records %1.</source>
        <translation>未记录：按“确定”将记录 %1。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Matches the linked file (%1).</source>
        <translation>与已关联的文件一致（%1）。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Changed since linked (now %1, linked %2): OK records the new one.</source>
        <translation>自关联以来已更改（当前 %1，关联时 %2）：按“确定”将记录新值。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>New link: OK records %1.</source>
        <translation>新关联：按“确定”将记录 %1。</translation>
    </message>
</context>
<context>
    <name>bs::widgets::SegmentForm</name>
    <message>
        <location filename="../widgets/src/segment_form.cpp" line="+432"/>
        <source>Browse…</source>
        <translation>浏览…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Browse for %1</source>
        <translation>浏览 %1</translation>
    </message>
    <message>
        <location line="+26"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Segment</source>
        <translation>片段</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Name:</source>
        <translation>名称：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The segment&apos;s name on the timeline and on the charts</source>
        <translation>片段在时间线和图表上的名称</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Cue at the start:</source>
        <translation>开始时的提示：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The scene switch fired when the segment starts (empty: none)</source>
        <translation>片段开始时触发的场景切换（留空：无）</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Cue&apos;s scene node:</source>
        <translation>提示的场景节点：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The scene node the cue refers to (empty: none)</source>
        <translation>提示所指的场景节点（留空：无）</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Lead-in:</source>
        <translation>导入时间：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The time of the transition from the previous segment; Automatic lets the time policy choose it</source>
        <translation>从上一片段过渡的时间；“自动”表示由时间策略选择</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Automatic</source>
        <translation>自动</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Hold</source>
        <translation>保持</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+29"/>
        <source>Duration:</source>
        <translation>时长：</translation>
    </message>
    <message>
        <location line="-28"/>
        <source>How long the platform stands still</source>
        <translation>平台静止的时长</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Via points</source>
        <translation>途经点</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The via-point table and the time policy edit this segment&apos;s script.</source>
        <translation>途经点表格和时间策略编辑此片段的脚本。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Generator</source>
        <translation>生成器</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Type:</source>
        <translation>类型：</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+25"/>
        <source>Sine</source>
        <translation>正弦</translation>
    </message>
    <message>
        <location line="-24"/>
        <location line="+74"/>
        <source>Sum of sines</source>
        <translation>正弦叠加</translation>
    </message>
    <message>
        <location line="-73"/>
        <location line="+107"/>
        <source>Bumps</source>
        <translation>颠簸</translation>
    </message>
    <message>
        <location line="-106"/>
        <location line="+147"/>
        <source>Waves</source>
        <translation>波浪</translation>
    </message>
    <message>
        <location line="-146"/>
        <location line="+194"/>
        <source>Earthquake</source>
        <translation>地震</translation>
    </message>
    <message>
        <location line="-189"/>
        <source>How long the generator plays (an earthquake record plays its own length)</source>
        <translation>生成器播放的时长（地震记录按其自身长度播放）</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Fade in and out:</source>
        <translation>淡入淡出：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The smooth fade at the start and at the end (at most half the duration)</source>
        <translation>开始和结束时的平滑淡变（最多为时长的一半）</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Axis</source>
        <translation>轴</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Amplitude</source>
        <translation>幅值</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Frequency</source>
        <translation>频率</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Phase</source>
        <translation>相位</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The sway&apos;s amplitude on %1 (0: this axis stands still)</source>
        <translation>%1 上摆动的幅值（0：此轴静止）</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>The sway&apos;s frequency</source>
        <translation>摆动的频率</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>The phase at the start</source>
        <translation>开始时的相位</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Largest %1:</source>
        <translation>%1 最大值：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The largest offset on this axis (0: it stands still)</source>
        <translation>此轴上的最大偏移（0：静止）</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Base frequency:</source>
        <translation>基频：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The components play at prime multiples of it</source>
        <translation>各分量以其素数倍频率播放</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Highest frequency:</source>
        <translation>最高频率：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No component above it (at least twice the base frequency)</source>
        <translation>没有高于此频率的分量（至少为基频的两倍）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Falloff:</source>
        <translation>衰减指数：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Amplitudes fall as the frequency to this power</source>
        <translation>幅值随频率的此次幂下降</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+41"/>
        <location line="+48"/>
        <location line="+70"/>
        <source>Seed:</source>
        <translation>种子：</translation>
    </message>
    <message>
        <location line="-158"/>
        <source>The same seed gives the same sway, bit for bit</source>
        <translation>相同的种子给出逐位相同的摆动</translation>
    </message>
    <message>
        <location line="+9"/>
        <location line="+108"/>
        <source>Axis:</source>
        <translation>轴：</translation>
    </message>
    <message>
        <location line="-99"/>
        <source>Height:</source>
        <translation>高度：</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>A bump&apos;s height (negative: a dip)</source>
        <translation>单次颠簸的高度（负值：下陷）</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Height spread:</source>
        <translation>高度离散：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Heights are drawn between (100 % - spread) and 100 % of the height</source>
        <translation>高度在高度的（100 % − 离散）到 100 % 之间随机抽取</translation>
    </message>
    <message>
        <location line="+3"/>
        <source> %</source>
        <translation> %</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Bumps a minute:</source>
        <translation>每分钟颠簸数：</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>On average</source>
        <translation>平均值</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Bump duration:</source>
        <translation>颠簸时长：</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>How long one bump takes</source>
        <translation>一次颠簸持续的时间</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The same seed gives the same bumps, bit for bit</source>
        <translation>相同的种子给出逐位相同的颠簸</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Spectrum:</source>
        <translation>波谱：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>JONSWAP</source>
        <translation>JONSWAP</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pierson-Moskowitz</source>
        <translation>Pierson-Moskowitz</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Significant height:</source>
        <translation>有效波高：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>H_s of the sea state</source>
        <translation>海况的 H_s</translation>
    </message>
    <message>
        <location line="+3"/>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Peak period:</source>
        <translation>谱峰周期：</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>T_p of the sea state</source>
        <translation>海况的 T_p</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Peak enhancement:</source>
        <translation>峰值增强：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>JONSWAP&apos;s gamma (1: Pierson-Moskowitz)</source>
        <translation>JONSWAP 的 gamma（1：Pierson-Moskowitz）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Heading:</source>
        <translation>来向：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Where the waves come from, from the board&apos;s x axis</source>
        <translation>波浪来向，从板的 x 轴量起</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Heave per metre:</source>
        <translation>每米升沉：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Platform heave per metre of wave elevation</source>
        <translation>每米波面高度对应的平台升沉</translation>
    </message>
    <message>
        <location line="+3"/>
        <source> mm/m</source>
        <translation> mm/m</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Tilt scale:</source>
        <translation>倾斜比例：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Platform tilt per unit of surface slope</source>
        <translation>每单位水面坡度对应的平台倾斜</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The same seed gives the same sea, bit for bit</source>
        <translation>相同的种子给出逐位相同的海况</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Source:</source>
        <translation>来源：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Synthetic (Kanai-Tajimi)</source>
        <translation>合成（Kanai-Tajimi）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Recorded ground acceleration</source>
        <translation>记录的地面加速度</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Record:</source>
        <translation>记录：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CSV of time and acceleration, or PEER AT2; relative to the project&apos;s folder</source>
        <translation>时间与加速度的 CSV 或 PEER AT2；相对于项目文件夹</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Ground acceleration records (*.csv *.at2 *.AT2);;All files (*)</source>
        <translation>地面加速度记录 (*.csv *.at2 *.AT2);;所有文件 (*)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Record&apos;s unit:</source>
        <translation>记录的单位：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>g</source>
        <translation>g</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>m/s²</source>
        <translation>m/s²</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Largest displacement:</source>
        <translation>最大位移：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The ground motion is scaled so that its largest offset is this</source>
        <translation>地面运动按比例缩放，使其最大偏移为此值</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Time scale:</source>
        <translation>时间比例：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Platform seconds per second of the earthquake (above 1: slower)</source>
        <translation>每秒地震对应的平台秒数（大于 1：更慢）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Ground frequency:</source>
        <translation>地面频率：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The Kanai-Tajimi ground filter&apos;s frequency</source>
        <translation>Kanai-Tajimi 地面滤波器的频率</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Ground damping:</source>
        <translation>地面阻尼：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The Kanai-Tajimi ground filter&apos;s damping ratio</source>
        <translation>Kanai-Tajimi 地面滤波器的阻尼比</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Build-up:</source>
        <translation>增强段：</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>The rise to full strength</source>
        <translation>升至全强度的时间</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Strong motion:</source>
        <translation>强震段：</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Time at full strength</source>
        <translation>全强度持续的时间</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Decay rate:</source>
        <translation>衰减率：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How fast the shaking dies away after the strong motion</source>
        <translation>强震段后震动消退的速度</translation>
    </message>
    <message>
        <location line="+3"/>
        <source> 1/s</source>
        <translation> 1/s</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The same seed gives the same earthquake, bit for bit</source>
        <translation>相同的种子给出逐位相同的地震</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Washout</source>
        <translation>洗出</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Recording:</source>
        <translation>记录：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CSV of time, ax, ay, az (m/s²) and p, q, r (°/s); relative to the project&apos;s folder</source>
        <translation>时间、ax、ay、az (m/s²) 与 p、q、r (°/s) 的 CSV；相对于项目文件夹</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Vehicle recordings (*.csv);;All files (*)</source>
        <translation>车辆记录 (*.csv);;所有文件 (*)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Translation high-pass</source>
        <translation>平移高通</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Tilt low-pass</source>
        <translation>倾斜低通</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rotation high-pass</source>
        <translation>旋转高通</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Order:</source>
        <translation>阶数：</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>1 or 2</source>
        <translation>1 或 2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Natural frequency:</source>
        <translation>固有频率：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The filter&apos;s natural (or corner) frequency</source>
        <translation>滤波器的固有（或转折）频率</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+18"/>
        <source> rad/s</source>
        <translation> rad/s</translation>
    </message>
    <message>
        <location line="-16"/>
        <source>Damping:</source>
        <translation>阻尼：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The damping ratio (second order only)</source>
        <translation>阻尼比（仅二阶）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Scale:</source>
        <translation>比例：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The gain on the channel&apos;s input</source>
        <translation>通道输入的增益</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Limits</source>
        <translation>限值</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Return to centre:</source>
        <translation>回中：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The first-order return-to-centre high-pass (0: none)</source>
        <translation>一阶回中高通（0：无）</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Tilt rate limit:</source>
        <translation>倾斜速率限值：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The fastest tilt coordination may tilt, below what a trainee notices</source>
        <translation>倾斜协调的最快倾斜速度，低于受训者可察觉的程度</translation>
    </message>
    <message>
        <location line="+3"/>
        <source> °/s</source>
        <translation> °/s</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Tilt limit:</source>
        <translation>倾斜限值：</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>The largest tilt</source>
        <translation>最大倾斜</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Filter rate:</source>
        <translation>滤波速率：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The rate the filters run at (the recording is interpolated onto it)</source>
        <translation>滤波器运行的速率（记录按线性插值到此速率）</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Sampling and limits</source>
        <translation>采样与限值</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Via points a second:</source>
        <translation>每秒途经点数：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The signal is sampled onto pinned via points at this rate</source>
        <translation>信号按此速率采样为固定的途经点</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>The pose the signal plays around (a workspace row: mm and degrees)</source>
        <translation>信号围绕其播放的位姿（工作空间的一行：毫米和度）</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Centre:</source>
        <translation>中心：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fit to limits</source>
        <translation>适配限值</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Scale the amplitude down to the largest that plans within every limit of the platform</source>
        <translation>将幅值缩小到在平台每项限值内可规划的最大值</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Select a segment on the timeline to edit it.</source>
        <translation>在时间线上选择一个片段以编辑。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Segment %1 of %2</source>
        <translation>片段 %1 / %2</translation>
    </message>
    <message>
        <location line="+47"/>
        <source>Fitted to %1 % of the amplitude.</source>
        <translation>已适配为幅值的 %1 %。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1 Fit to limits scales it down to what the platform can play.</source>
        <translation>%1 “适配限值”可将其缩小到平台能播放的幅度。</translation>
    </message>
</context>
<context>
    <name>bs::widgets::SegmentPreview</name>
    <message>
        <location line="-833"/>
        <source>Preview of the segment&apos;s motion</source>
        <translation>片段运动预览</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The pose the segment plays around its centre, before planning (mm and degrees over the segment&apos;s own time)</source>
        <translation>片段围绕其中心播放的位姿，规划之前（在片段自身时间上的毫米和度）</translation>
    </message>
    <message>
        <location line="+72"/>
        <source>This segment has no pose signal to preview.</source>
        <translation>此片段没有可预览的位姿信号。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Time [s]</source>
        <translation>时间 [s]</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>mm, °</source>
        <translation>mm, °</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>The signal stands still: every amplitude is zero.</source>
        <translation>信号静止：所有幅值均为零。</translation>
    </message>
</context>
<context>
    <name>bs::widgets::SessionTimeline</name>
    <message>
        <location filename="../widgets/src/session_timeline.cpp" line="+150"/>
        <source>%1 – not planned</source>
        <translation>%1 – 未规划</translation>
    </message>
    <message>
        <location line="+79"/>
        <source>Session timeline</source>
        <translation>会话时间线</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>One script, no session. Add a segment to make a session of parts (sway, waves, an earthquake, a hold...).</source>
        <translation>单个脚本，不是会话。添加片段即可由各部分组成会话（摆动、波浪、地震、保持……）。</translation>
    </message>
    <message>
        <location line="+21"/>
        <location line="+133"/>
        <source>Sine sway</source>
        <translation>正弦摆动</translation>
    </message>
    <message>
        <location line="-133"/>
        <source>A slow side-to-side roll (3° at 0.2 Hz)</source>
        <translation>缓慢的左右横滚（0.2 Hz 下 3°）</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+138"/>
        <source>Sum of sines sway</source>
        <translation>正弦叠加摆动</translation>
    </message>
    <message>
        <location line="-137"/>
        <source>Pseudo-random sway in roll and pitch, for perturbation training</source>
        <translation>横滚和俯仰上的伪随机摆动，用于扰动训练</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+112"/>
        <location line="+33"/>
        <source>Bumps</source>
        <translation>颠簸</translation>
    </message>
    <message>
        <location line="-145"/>
        <source>Random bumps as on a rough path (8 mm, 6 a minute)</source>
        <translation>如同在崎岖路面上的随机颠簸（8 毫米，每分钟 6 次）</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+113"/>
        <location line="+38"/>
        <source>Waves</source>
        <translation>波浪</translation>
    </message>
    <message>
        <location line="-151"/>
        <source>A board on a sea state (JONSWAP, 1 m, 8 s)</source>
        <translation>海况上的冲浪板（JONSWAP，1 米，8 秒）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Earthquake (synthetic)</source>
        <translation>地震（合成）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Filtered noise under a build-up, strong and decay envelope, 30 mm at most</source>
        <translation>在增强、强震和衰减包络下的滤波噪声，最大 30 毫米</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Earthquake from a record…</source>
        <translation>来自记录的地震…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A recorded ground acceleration (CSV of time and acceleration, or PEER AT2)</source>
        <translation>记录的地面加速度（时间与加速度的 CSV 或 PEER AT2）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Washout from a recording…</source>
        <translation>来自记录的洗出…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A vehicle&apos;s specific force and angular velocity through the classical washout</source>
        <translation>车辆的比力和角速度经经典洗出算法处理</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+92"/>
        <source>Hold</source>
        <translation>保持</translation>
    </message>
    <message>
        <location line="-92"/>
        <source>Stand still for 5 s</source>
        <translation>静止 5 秒</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+89"/>
        <source>Via points</source>
        <translation>途经点</translation>
    </message>
    <message>
        <location line="-89"/>
        <source>A script of typed via points</source>
        <translation>由输入的途经点组成的脚本</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+2"/>
        <source>Add segment</source>
        <translation>添加片段</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>Add a segment after the selected one</source>
        <translation>在所选片段之后添加一个片段</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Duplicate segment</source>
        <translation>复制片段</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Insert a copy of the selected segment after it (Ctrl+D)</source>
        <translation>在所选片段之后插入其副本 (Ctrl+D)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Delete segment</source>
        <translation>删除片段</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Delete the selected segment (Delete)</source>
        <translation>删除所选片段 (Delete)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Move segment earlier</source>
        <translation>片段提前</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Play the selected segment one earlier (Ctrl+Shift+Left)</source>
        <translation>将所选片段提前一位播放 (Ctrl+Shift+Left)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Move segment later</source>
        <translation>片段推后</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Play the selected segment one later (Ctrl+Shift+Right)</source>
        <translation>将所选片段推后一位播放 (Ctrl+Shift+Right)</translation>
    </message>
    <message>
        <location line="+61"/>
        <source>Washout</source>
        <translation>洗出</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Sine</source>
        <translation>正弦</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Sum of sines</source>
        <translation>正弦叠加</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+83"/>
        <source>Earthquake record</source>
        <translation>地震记录</translation>
    </message>
    <message>
        <location line="-82"/>
        <source>Synthetic earthquake</source>
        <translation>合成地震</translation>
    </message>
    <message>
        <location line="+39"/>
        <location line="+7"/>
        <source>Earthquake</source>
        <translation>地震</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>Ground acceleration records (*.csv *.at2 *.AT2);;All files (*)</source>
        <translation>地面加速度记录 (*.csv *.at2 *.AT2);;所有文件 (*)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Vehicle recording</source>
        <translation>车辆记录</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Vehicle recordings (*.csv);;All files (*)</source>
        <translation>车辆记录 (*.csv);;所有文件 (*)</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>%1 (copy)</source>
        <translation>%1（副本）</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Deleted the segment “%1” (Ctrl+Z brings it back).</source>
        <translation>已删除片段“%1”（Ctrl+Z 可恢复）。</translation>
    </message>
    <message>
        <location line="+78"/>
        <source>Segment %1: %2, %3</source>
        <translation>片段 %1：%2，%3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;%2, segment %3 of %4</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;%2，第 %3 个片段，共 %4 个</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Planned: %1 s to %2 s (lead-in from %3 s)</source>
        <translation>已规划：%1 秒至 %2 秒（导入从 %3 秒开始）</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>About %1 s (not planned yet)</source>
        <translation>约 %1 秒（尚未规划）</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Drag or press Ctrl+Shift+Left/Right to move it; Delete deletes it.</source>
        <translation>拖动或按 Ctrl+Shift+Left/Right 移动；按 Delete 删除。</translation>
    </message>
</context>
<context>
    <name>bs::widgets::SummaryStrip</name>
    <message>
        <location filename="../widgets/src/summary_strip.cpp" line="+56"/>
        <source>%1 % (L%2)</source>
        <translation>%1 %（L%2）</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Total time</source>
        <translation>总时长</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>The running time of the plan</source>
        <translation>规划的运行时长</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>T_min (velocity bound)</source>
        <translation>T_min（速度下界）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The least total time the velocity limits allow (eq. 23); the acceleration limits may need more</source>
        <translation>速度上限所允许的最短总时长（式 23）；加速度上限可能需要更长时间</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Integral of the squared jerk over all cylinders (eq. 15), mm²/s⁵</source>
        <translation>所有电动缸加加速度平方的积分（式 15），mm²/s⁵</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Equal baseline</source>
        <translation>等间隔基准</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The jerk of the ordinary spline with equal intervals and the same total time</source>
        <translation>相同总时长下，等间隔普通样条的加加速度</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Ratio</source>
        <translation>比值</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Jerk of the plan as a share of the baseline&apos;s</source>
        <translation>规划的加加速度占基准的比例</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Verdict</source>
        <translation>判定</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Whether every limit holds (checked exactly)</source>
        <translation>是否满足每一项限值（精确校验）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Largest |v|</source>
        <translation>最大 |v|</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The largest speed of any cylinder as a share of its limit</source>
        <translation>任一电动缸的最大速度占其上限的比例</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Largest |a|</source>
        <translation>最大 |a|</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The largest acceleration of any cylinder as a share of its limit</source>
        <translation>任一电动缸的最大加速度占其上限的比例</translation>
    </message>
    <message>
        <location line="+89"/>
        <location line="+12"/>
        <source>Not planned</source>
        <translation>未规划</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Cancelled</source>
        <translation>已取消</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+1"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>%1 % (interval caps bind)</source>
        <translation>%1 %（区间上限起作用）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The plan&apos;s jerk is above the equal baseline&apos;s: the min_speed policy caps every interval so that each cylinder keeps its minimum speed (eq. 21), and where the caps bind the plan cannot use the baseline&apos;s equal intervals.</source>
        <translation>规划的加加速度高于等间隔基线：min_speed 策略为每个区间设定上限，使每个电动缸保持其最低速度（式 21）；在上限起作用之处，规划无法采用基线的等间隔。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 % (pins bind)</source>
        <translation>%1 %（固定到达时刻起作用）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The plan&apos;s jerk is above the equal baseline&apos;s: the baseline keeps the holds but not the pins and interval bounds, which the plan must meet.</source>
        <translation>该方案的加加速度高于等间隔基准：基准保留了停留，但不含方案必须满足的固定到达时刻和间隔界限。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 % (above the baseline)</source>
        <translation>%1 %（高于基线）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The optimiser stopped at a plan with more jerk than the equal baseline of the same total time.</source>
        <translation>优化器停在了一个加加速度高于相同总时长等间隔基线的规划上。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <location line="+15"/>
        <location line="+4"/>
        <source>%1, %2 % of the %3 % margin</source>
        <translation>%1，为 %3 % 余量的 %2 %</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>✔ Feasible</source>
        <translation>✔ 可行</translation>
    </message>
    <message>
        <location line="-7"/>
        <source>✖ Infeasible</source>
        <translation>✖ 超出限值</translation>
    </message>
    <message>
        <location line="-176"/>
        <source>Jerk [mm²/s⁵]</source>
        <translation>加加速度 [mm²/s⁵]</translation>
    </message>
    <message>
        <location line="+195"/>
        <source>⚠ Near the |v| limit (L%1)</source>
        <translation>⚠ 接近 |v| 限值（L%1）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>⚠ Near the |a| limit (L%1)</source>
        <translation>⚠ 接近 |a| 限值（L%1）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Feasible, but cylinder %1 reaches %2 % of its velocity limit (a warning above %3 %).</source>
        <translation>可行，但电动缸 %1 达到其速度限值的 %2 %（超过 %3 % 即警告）。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Feasible, but cylinder %1 reaches %2 % of its acceleration limit (a warning above %3 %).</source>
        <translation>可行，但电动缸 %1 达到其加速度限值的 %2 %（超过 %3 % 即警告）。</translation>
    </message>
    <message numerus="yes">
        <location line="+29"/>
        <source>Every one of the %n segments and the transitions between them planned within every limit.</source>
        <translation>
            <numerusform>全部 %n 个片段及其间的过渡均在每项限值内规划完成。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+5"/>
        <source>✖ %1 of %n segments failed</source>
        <translation>
            <numerusform>✖ %n 个片段中有 %1 个失败</numerusform>
        </translation>
    </message>
    <message>
        <location line="+16"/>
        <source>First solve</source>
        <translation>首次求解</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Refining</source>
        <translation>细化</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Searching for the shortest time</source>
        <translation>搜索最短时长</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>%1: step %2</source>
        <translation>%1：第 %2 步</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Objective %1, worst limit excess %2 %</source>
        <translation>目标值 %1，最大超限 %2 %</translation>
    </message>
</context>
<context>
    <name>bs::widgets::TimePolicyPanel</name>
    <message>
        <location filename="../widgets/src/time_policy_panel.cpp" line="+75"/>
        <source>Fixed total time</source>
        <translation>固定总时长</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Faster or smoother</source>
        <translation>更快或更平稳</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Minimum speed</source>
        <translation>最低速度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Equal intervals (ordinary spline)</source>
        <translation>等间隔（普通样条）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How the time between the via points is chosen</source>
        <translation>途经点之间的时间如何分配</translation>
    </message>
    <message>
        <location line="+20"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Total time T:</source>
        <translation>总时长 T(&amp;T)：</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>T_min of eq. 23: the least total time in which every cylinder can cover its path within its velocity limit. It bounds the velocity only; the acceleration limits may need more time.</source>
        <translation>式 23 的 T_min：每个电动缸在其速度上限内走完路径所需的最短总时长。它只是速度的下界；加速度上限可能需要更长时间。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Velocity bound:</source>
        <translation>速度下界：</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Faster</source>
        <translation>更快</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Left: a shorter motion with more jerk. Right: a longer, smoother motion. The middle is the default.</source>
        <translation>向左：运动更短，加加速度更大（冲击更明显）。向右：运动更长、更平稳。中间为默认值。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Smoother</source>
        <translation>更平稳</translation>
    </message>
    <message>
        <location line="+15"/>
        <source> mm/s</source>
        <translation> mm/s</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Minimum speed:</source>
        <translation>最低速度(&amp;M)：</translation>
    </message>
    <message>
        <location line="-76"/>
        <source>P&amp;olicy:</source>
        <translation>时间策略(&amp;O)：</translation>
    </message>
    <message>
        <location line="+83"/>
        <source>Optimise the virtual &amp;knots (smoother start and end)</source>
        <translation>优化虚拟节点(&amp;K)（起止更平稳）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The two virtual knots that meet the start and end conditions sit in the middle of the first and last interval; optimising their place usually lowers the jerk further</source>
        <translation>满足起止条件的两个虚拟节点位于第一个和最后一个间隔的中点；优化其位置通常能进一步降低加加速度</translation>
    </message>
    <message>
        <location line="+79"/>
        <source>T_min = %1 s (cylinder %2)</source>
        <translation>T_min = %1 s（电动缸 %2）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>unknown while via points are out of reach</source>
        <translation>途经点无法到达时未知</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>In every interval the fastest cylinder moves at least this fast on average; this caps the time of each interval.</source>
        <translation>在每个间隔内，最快的电动缸的平均速度至少达到此值；这限定了每个间隔的最长时间。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The platform sets a different minimum speed per cylinder; a value here sets the same for all six.</source>
        <translation>平台为每个电动缸设置了不同的最低速度；在此输入的值会为六个电动缸设置相同的值。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Time weight %1 /s, jerk weight %2 s⁵/mm²</source>
        <translation>时间权重 %1 /s，加加速度权重 %2 s⁵/mm²</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The motion takes exactly T; the time between the via points is chosen for the least jerk.</source>
        <translation>运动恰好用时 T；途经点之间的时间按加加速度最小来分配。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The planner balances the running time against the jerk; move the slider towards the side that matters more.</source>
        <translation>规划器在运行时长与加加速度之间权衡；请将滑块移向更重要的一侧。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The motion never dawdles: each interval is short enough for the minimum speed, and the jerk is as low as possible.</source>
        <translation>运动不会拖沓：每个间隔都足够短以满足最低速度，同时加加速度尽可能低。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Equal time between the via points, not optimised: the paper&apos;s ordinary cubic spline, for comparison.</source>
        <translation>途经点之间时间相等，未经优化：即论文中的普通三次样条，用于对比。</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>The total time %1 s is below T_min = %2 s, the least time in which cylinder %3 can cover its path at its velocity limit. Planning waits until T is at least T_min.</source>
        <translation>总时长 %1 s 低于 T_min = %2 s，即电动缸 %3 以其速度上限走完其路径所需的最短时间。T 不小于 T_min 之前不会开始规划。</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Use T = %1 s</source>
        <translation>使用 T = %1 s</translation>
    </message>
</context>
<context>
    <name>bs::widgets::TransportBar</name>
    <message>
        <location filename="../widgets/src/transport_bar.cpp" line="+36"/>
        <source>%1 (%2)</source>
        <extracomment>A button&apos;s tooltip: %1 what it does, %2 its key.</extracomment>
        <translation>%1（%2）</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 s / %2 s</source>
        <extracomment>The time read-out: %1 the time cursor, %2 the length of the motion, in seconds.</extracomment>
        <translation>%1 s / %2 s</translation>
    </message>
    <message>
        <location line="+128"/>
        <source>Step back</source>
        <translation>后退一步</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Step back %1 s</source>
        <translation>后退 %1 s</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Step forward</source>
        <translation>前进一步</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Step forward %1 s</source>
        <translation>前进 %1 s</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1×</source>
        <extracomment>A playback speed: %1 times real time.</extracomment>
        <translation>%1×</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Playback speed relative to real time</source>
        <translation>相对于实时的播放速度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Playback speed</source>
        <translation>播放速度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Playback position: drag to move the time cursor</source>
        <translation>播放位置：拖动以移动时间光标</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Playback position</source>
        <translation>播放位置</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Time cursor / length of the motion</source>
        <translation>时间光标 / 运动时长</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Pause</source>
        <translation>暂停</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Play</source>
        <translation>播放</translation>
    </message>
</context>
<context>
    <name>bs::widgets::ViaPointEditor</name>
    <message>
        <location filename="../widgets/src/via_point_editor.cpp" line="+222"/>
        <source>The value was not changed: %1</source>
        <translation>数值未更改：%1</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>Add</source>
        <translation>添加</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Add a via point at the end (a copy of the last one)</source>
        <translation>在末尾添加途经点（复制最后一个）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Insert</source>
        <translation>插入</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Insert a via point above the current one, halfway to the one before</source>
        <translation>在当前途经点上方插入途经点，位于它与前一个途经点的中间</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Duplicate</source>
        <translation>创建副本</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Duplicate the selected via points</source>
        <translation>为所选途经点创建副本</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Delete</source>
        <translation>删除</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Delete the selected via points</source>
        <translation>删除所选途经点</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Up</source>
        <translation>上移</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Move the selected via points up</source>
        <translation>上移所选途经点</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Down</source>
        <translation>下移</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Move the selected via points down</source>
        <translation>下移所选途经点</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Copy</source>
        <translation>复制</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Copy the selected via points as tab-separated text</source>
        <translation>将所选途经点复制为制表符分隔的文本</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Paste</source>
        <translation>粘贴</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Paste rows of six numbers (from a spreadsheet) after the current via point</source>
        <translation>在当前途经点之后粘贴若干行，每行六个数字（可来自电子表格）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Clear pin</source>
        <translation>清除固定</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Let the planner choose when the selected via points are reached</source>
        <translation>由规划器决定何时到达所选途经点</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Add a via point</source>
        <translation>添加途经点</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Insert a via point</source>
        <translation>插入途经点</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>A motion needs at least two via points; they were not deleted.</source>
        <translation>一段运动至少需要两个途经点；未删除。</translation>
    </message>
    <message>
        <location line="+71"/>
        <source>Nothing was pasted: %1</source>
        <translation>未粘贴任何内容：%1</translation>
    </message>
</context>
</TS>
