// The arguments of balance-studio, parsed once by QCommandLineParser (cli_parser.cpp), which also
// decides whether a window is wanted. The window is `balance-studio [PROJECT]` and
// `--screenshot OUT.png [--at SECONDS] [PROJECT]`; `--plan`, `--export`, `--verify`, `--report`
// and `--import-recording` are headless (cli_actions.cpp). README.md, "Command line", documents
// every option and exit status.
#pragma once

#include "model/pipeline.h"
#include "model/recording_import.h"
#include "planner/types.h"

#include <QCoreApplication>
#include <QString>
#include <QStringList>

#include <optional>

namespace bs::app {

//! The translation context of every line the command line prints (cli_*.cpp).
struct CommandLine
{
    Q_DECLARE_TR_FUNCTIONS(CommandLine)
};

//! The process exit status; scripts rely on these values (README, "Command line").
enum class ExitCode : int
{
    Ok = 0,         //!< a feasible plan, a written export, a motion file that passes --verify
    BadInput = 1,   //!< unreadable file, bad JSON, invalid project, planner input error, a scene
                    //!< problem, an unwritable output, a motion file that fails --verify
    BadUsage = 2,   //!< unknown option, bad option value, nothing to do, a window without a display
    Infeasible = 3, //!< no plan within the limits: summary and violations are printed
};

//! What the arguments ask for. Parsing needs no QCoreApplication instance, so that main() can
//! choose between a headless QCoreApplication and a QApplication for the window (the texts are
//! in the user's language once the application has installed its translator).
struct CommandLineRequest
{
    enum class Action
    {
        Plan,       //!< --plan PROJECT: plan headless, print the summary or JSON
        Export,     //!< --export OUT --project PROJECT: plan and write a motion file
        Verify,     //!< --verify MOTION: check a motion file independently
        Report,     //!< --report OUT.png|OUT.pdf --project PROJECT: the four charts
        Window,     //!< [PROJECT] with no action: the window
        Screenshot, //!< --screenshot OUT.png [PROJECT]: the window, planned, to a PNG (--at)
        //! --import-recording REC --out PROJECT: a recording to a project of pinned via points
        ImportRecording,
        //! --assess REC [--compare REC2] [--from S] [--to S] [--json] [--report OUT.pdf]
        Assess,
        Help,       //!< --help: the full help on stdout
        Version,    //!< --version
        UsageError, //!< `error` says what is wrong with the arguments
    };
    Action action = Action::UsageError;
    QString projectPath;                       //!< the PROJECT argument, as given
    bool json = false;                         //!< --json: one JSON object on stdout
    std::optional<planner::PolicyKind> policy; //!< --policy: overrides the project's
    std::optional<double> totalTime;           //!< --total-time: overrides the project's [s]
    bool findShortestTime = false;             //!< --find-shortest-time (with --plan)
    //! --export OUT / --report OUT / --screenshot OUT / --out PROJECT (--import-recording)
    QString outputPath;
    QString motionPath;                         //!< --verify MOTION
    double rateHz = kDefaultSampleRateHz;       //!< --rate [Hz], kMinSampleRateHz-kMaxSampleRateHz
    ExportFormat format = ExportFormat::Motion; //!< --format, else from OUT's extension
    QString scenePath;                          //!< --scene FILE: overrides the project's scene
    std::optional<double> atSeconds;            //!< --at (with --screenshot): the cursor [s], >= 0
    QString recordingPath;                      //!< --import-recording REC
    //! --interval, --segment-table, --gain, --tilt-gain (with --import-recording)
    RecordingImportSettings importSettings;
    QString presetName = QStringLiteral("g-balance"); //!< --preset (with --import-recording)
    //! --compare REC2 (with --assess; --assess REC is `recordingPath`, --report OUT.pdf is
    //! `outputPath`, --segment-table is `importSettings.fractions`)
    QString comparedPath;
    std::optional<double> fromSeconds; //!< --from (with --assess) [s]
    std::optional<double> toSeconds;   //!< --to (with --assess) [s]
    QString error;                     //!< one line, for UsageError
    QString helpText;                  //!< the full help, for --help

    //! The window and the screenshot need a QApplication; everything else runs headless.
    bool needsWindow() const { return action == Action::Window || action == Action::Screenshot; }
};

//! Parses the arguments (arguments[0] is the program name).
CommandLineRequest parseCommandLine(const QStringList &arguments);

//! The program's name for messages ("balance-studio").
QString programName();

//! "balance-studio: MESSAGE (see --help)", one line.
QString usageErrorLine(const QString &message);

} // namespace bs::app
