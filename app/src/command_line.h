// The command line of balance-studio: `--plan PROJECT [--json] [--policy KIND] [--total-time S]`
// plans a project headless (no window, no display) and prints a summary or one JSON object;
// `--export OUT --project PROJECT [--rate HZ] [--format motion|csv|gltf] [--scene FILE]` plans and
// writes a motion file; `--verify MOTION [--json]` checks one without trusting its writer.
#pragma once

#include "planner/types.h"

#include <QCoreApplication>
#include <QString>
#include <QStringList>

#include <optional>

class QTextStream;

namespace bs::app {

//! The process exit status; scripts rely on these values (README, "Command line").
enum class ExitCode : int
{
    Ok = 0,         //!< a feasible plan, a written export, a motion file that passes --verify
    BadInput = 1,   //!< unreadable file, bad JSON, invalid project, planner input error, a scene
                    //!< problem, an unwritable output, a motion file that fails --verify
    BadUsage = 2,   //!< unknown option, bad option value, nothing to do
    Infeasible = 3, //!< no plan within the limits: summary and violations are printed
};

//! What the arguments ask for. Parsing needs no QCoreApplication instance, so that main() can
//! choose between a headless QCoreApplication and a QApplication for the window.
struct CommandLineRequest
{
    enum class Action
    {
        Plan,       //!< --plan PROJECT: plan headless, print the summary or JSON
        Export,     //!< --export OUT --project PROJECT: plan and write a motion file
        Verify,     //!< --verify MOTION: check a motion file independently
        Report,     //!< --report OUT.png|OUT.pdf --project PROJECT: the four charts
        OpenWindow, //!< [PROJECT] with no action: main() opens the window
        Help,       //!< --help: the full help on stdout
        Version,    //!< --version
        UsageError, //!< `error` says what is wrong with the arguments
    };
    Action action = Action::UsageError;
    QString projectPath;                       //!< the PROJECT argument, as given
    bool json = false;                         //!< --json: one JSON object on stdout
    std::optional<planner::PolicyKind> policy; //!< --policy: overrides the project's
    std::optional<double> totalTime;           //!< --total-time: overrides the project's [s]
    QString outputPath;                        //!< --export OUT / --report OUT
    QString motionPath;                        //!< --verify MOTION
    double rateHz = 100.0;                     //!< --rate [Hz], 10-1000
    enum class Format
    {
        Motion, //!< the JSON motion file (docs/motion-format.md)
        Csv,    //!< time and six lengths
        Gltf,   //!< the scene with the platform node's animation, binary glTF (.glb)
    };
    Format format = Format::Motion; //!< --format, else from OUT's extension
    QString scenePath;              //!< --scene FILE: overrides the project's scene
    QString error;                  //!< one line, for UsageError
    QString helpText;               //!< the full help, for --help
    QString usageText;              //!< the short help for a bare invocation
};

class CommandLine
{
    Q_DECLARE_TR_FUNCTIONS(CommandLine)

public:
    //! Parses the arguments (arguments[0] is the program name).
    static CommandLineRequest parse(const QStringList &arguments);

    //! Carries out a parsed request: results go to `out`, the one-line reason for a non-zero exit
    //! to `err`. Returns the process exit status (ExitCode).
    static int run(const CommandLineRequest &request, QTextStream &out, QTextStream &err);

    //! parse() and run() in one.
    static int run(const QStringList &arguments, QTextStream &out, QTextStream &err);
};

} // namespace bs::app
