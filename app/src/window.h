// The window path of balance-studio: `balance-studio [PROJECT]` opens the main window, and
// `balance-studio --screenshot OUT.png [PROJECT]` renders it, planned, to a PNG without a display.
// Only this path makes a QApplication; --plan and the other headless actions never do. The window
// (not the screenshot) autosaves and offers what a crash left (issue 14).
#pragma once

#include "cli_parser.h"

namespace bs::app {

//! Runs the window on the request's PROJECT, or renders the screenshot (Action::Screenshot) to
//! its output path. Returns the process exit status.
int runWindow(int &argc, char *argv[], const CommandLineRequest &request);

} // namespace bs::app
