// The headless actions of balance-studio: --plan, --export, --verify, --report and
// --import-recording (and --help, --version, usage errors), each a call of the model's pipeline
// plus what it prints.
#pragma once

#include "cli_parser.h"

class QTextStream;

namespace bs::app {

//! Carries out a parsed request: results go to `out`, the one-line reason for a non-zero exit
//! to `err`. Returns the process exit status (ExitCode). The window actions are main()'s.
int runCommandLine(const CommandLineRequest &request, QTextStream &out, QTextStream &err);

//! The one line for `balance-studio [PROJECT]` where no display is available.
QString noDisplayLine();

} // namespace bs::app
