// The command line of balance-studio: `--plan PROJECT [--json] [--policy KIND] [--total-time S]`
// plans a project headless (no window, no display) and prints a summary or one JSON object.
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
    Ok = 0,         //!< a feasible plan (or --help, --version)
    BadInput = 1,   //!< unreadable file, bad JSON, invalid project, planner input error
    BadUsage = 2,   //!< unknown option, bad option value, nothing to do
    Infeasible = 3, //!< no plan within the limits: summary and violations are printed
};

//! What the arguments ask for. Parsing needs no QCoreApplication instance, so that main() can
//! choose between a headless QCoreApplication and, once the window exists, a QApplication.
struct CommandLineRequest
{
    enum class Action
    {
        Plan,       //!< --plan PROJECT: plan headless, print the summary or JSON
        OpenWindow, //!< [PROJECT] without --plan: the window (a later issue; usage error for now)
        Help,       //!< --help: the full help on stdout
        Version,    //!< --version
        UsageError, //!< `error` says what is wrong with the arguments
    };
    Action action = Action::UsageError;
    QString projectPath;                       //!< the PROJECT argument, as given
    bool json = false;                         //!< --json: one JSON object on stdout
    std::optional<planner::PolicyKind> policy; //!< --policy: overrides the project's
    std::optional<double> totalTime;           //!< --total-time: overrides the project's [s]
    QString error;                             //!< one line, for UsageError
    QString helpText;                          //!< the full help, for --help
    QString usageText;                         //!< the short help for a bare invocation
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
