// balance-studio: main() only makes the application object; the command line is CommandLine.
#include "command_line.h"

#include <QCoreApplication>
#include <QTextStream>

#include <cstdio>

using namespace Qt::StringLiterals;

int main(int argc, char *argv[])
{
    // Headless: --plan needs no window and no display. When the window arrives, main() picks a
    // QApplication for CommandLineRequest::Action::OpenWindow (CommandLine::parse needs no app).
    QCoreApplication application(argc, argv);
    QCoreApplication::setApplicationName(u"balance-studio"_s);
    QCoreApplication::setApplicationVersion(QStringLiteral(BS_VERSION));
    QTextStream out(stdout);
    QTextStream err(stderr);
    return bs::app::CommandLine::run(QCoreApplication::arguments(), out, err);
}
