// The window path of balance-studio: `balance-studio [PROJECT]` opens the main window, and
// `balance-studio --screenshot OUT.png [PROJECT]` renders it, planned, to a PNG without a display.
// Only this path makes a QApplication; --plan and the other headless actions never do.
#pragma once

#include <QString>

#include <optional>

namespace bs::app {

struct WindowRequest
{
    QString projectPath;    //!< "" for a new project
    QString screenshotPath; //!< "" to open the window interactively
};

//! The window request the arguments make, or nullopt when they ask for something else (--plan,
//! --help, a usage error, ...), which CommandLine then handles.
std::optional<WindowRequest> windowRequest(int argc, char *argv[]);

//! Runs the window (or renders the screenshot). Returns the process exit status.
int runWindow(int &argc, char *argv[], const WindowRequest &request);

} // namespace bs::app
