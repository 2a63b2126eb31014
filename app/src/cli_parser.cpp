#include "cli_parser.h"

#include "model/cell_value.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QFileInfo>

#include <cmath>

using namespace Qt::StringLiterals;

namespace bs::app {

namespace {

using Action = CommandLineRequest::Action;

} // namespace

QString programName()
{
    const QString name = QCoreApplication::applicationName();
    return name.isEmpty() ? u"balance-studio"_s : name;
}

QString usageErrorLine(const QString &message)
{
    return CommandLine::tr("%1: %2 (see --help)").arg(programName(), message).simplified();
}

CommandLineRequest parseCommandLine(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(CommandLine::tr(
        "Balance Studio plans optimal-jerk motions for the six cylinders of the G-Balance "
        "training platform.\n\nExit status: 0 a feasible plan (a written export, a motion "
        "file that passes --verify, a written import), 1 bad input (or a motion file that "
        "fails --verify), 2 bad usage, 3 no feasible plan."));
    const QCommandLineOption helpOption = parser.addHelpOption();
    const QCommandLineOption versionOption = parser.addVersionOption();
    const QCommandLineOption planOption(
        u"plan"_s, CommandLine::tr("Plan PROJECT without a window and print a summary."));
    const QCommandLineOption jsonOption(
        u"json"_s,
        CommandLine::tr("With --plan, --verify or --import-recording: print one JSON object "
                        "instead of the summary."));
    const QCommandLineOption policyOption(
        u"policy"_s,
        CommandLine::tr(
            "With --plan, --export or --report: use the time policy KIND (fixed, weighted, "
            "min_speed or equal) instead of the project's."),
        CommandLine::tr("KIND"));
    const QCommandLineOption totalTimeOption(
        u"total-time"_s,
        CommandLine::tr(
            "With --plan, --export or --report: the total time in seconds for the fixed and "
            "equal policies, instead of the project's."),
        CommandLine::tr("SECONDS"));
    const QCommandLineOption shortestOption(
        u"find-shortest-time"_s,
        CommandLine::tr("With --plan and the fixed policy: also search the smallest total time "
                        "with a feasible plan (keeping the pins and holds)."));
    const QCommandLineOption exportOption(
        u"export"_s,
        CommandLine::tr(
            "Plan --project PROJECT without a window or a display and write the motion to OUT."),
        CommandLine::tr("OUT"));
    const QCommandLineOption projectOption(
        u"project"_s, CommandLine::tr("With --export or --report: the project file to plan."),
        CommandLine::tr("PROJECT"));
    const QCommandLineOption rateOption(
        u"rate"_s,
        CommandLine::tr("With --export: the sample rate in Hz, %1 to %2 (default %3).")
            .arg(kMinSampleRateHz)
            .arg(kMaxSampleRateHz)
            .arg(kDefaultSampleRateHz),
        CommandLine::tr("HZ"));
    const QCommandLineOption formatOption(
        u"format"_s,
        CommandLine::tr(
            "With --export: motion (the JSON motion file), csv (time and six lengths) or gltf "
            "(the scene with the platform's animation: binary for OUT.glb, text for "
            "OUT.gltf); default from OUT's extension, else motion."),
        CommandLine::tr("FORMAT"));
    const QCommandLineOption sceneOption(
        u"scene"_s,
        CommandLine::tr(
            "With --export: use the scene FILE instead of the project's (same node names)."),
        CommandLine::tr("FILE"));
    const QCommandLineOption verifyOption(
        u"verify"_s,
        CommandLine::tr(
            "Check the motion file MOTION (JSON, CSV or glTF) without trusting its writer; "
            "exit 0 when it passes, 1 with the first violation."),
        CommandLine::tr("MOTION"));
    const QCommandLineOption reportOption(
        u"report"_s,
        CommandLine::tr("Plan --project PROJECT and render the four charts (position, velocity, "
                        "acceleration, jerk per cylinder) to OUT.png or OUT.pdf."),
        CommandLine::tr("OUT"));
    const QCommandLineOption screenshotOption(
        u"screenshot"_s,
        CommandLine::tr(
            "Open the window on PROJECT without a display, plan it, write the window to "
            "OUT.png and exit."),
        CommandLine::tr("OUT.png"));
    const QCommandLineOption atOption(
        u"at"_s,
        CommandLine::tr("With --screenshot: put the time cursor SECONDS into the motion (0 or "
                        "more) before the window is written."),
        CommandLine::tr("SECONDS"));
    const QCommandLineOption importOption(
        u"import-recording"_s,
        CommandLine::tr("Read the recording REC (joints and trunk tilt over time) and write a "
                        "project to --out: the centre of gravity's displacement and the tilt, "
                        "every --interval seconds, as pinned via points."),
        CommandLine::tr("REC"));
    const QCommandLineOption outOption(
        u"out"_s, CommandLine::tr("With --import-recording: the project file to write."),
        CommandLine::tr("PROJECT"));
    const QCommandLineOption intervalOption(
        u"interval"_s,
        CommandLine::tr("With --import-recording: the seconds between via points, %1 to %2 "
                        "(default 1, the paper's).")
            .arg(kImportMinIntervalS)
            .arg(kImportMaxIntervalS),
        CommandLine::tr("SECONDS"));
    const QCommandLineOption segmentTableOption(
        u"segment-table"_s,
        CommandLine::tr("With --import-recording: where the thigh's and the calf's centres of "
                        "gravity lie between their joints: paper (0.39 and 0.42, the default) "
                        "or de-leva (0.4095 and 0.4459)."),
        CommandLine::tr("TABLE"));
    const QCommandLineOption gainOption(
        u"gain"_s,
        CommandLine::tr("With --import-recording: times the centre of gravity's displacement, 0 "
                        "to %1 (default 1).")
            .arg(kImportMaxGain),
        CommandLine::tr("G"));
    const QCommandLineOption tiltGainOption(
        u"tilt-gain"_s,
        CommandLine::tr("With --import-recording: times the trunk tilt, 0 to %1 (default 1).")
            .arg(kImportMaxGain),
        CommandLine::tr("G"));
    const QCommandLineOption presetOption(
        u"preset"_s,
        CommandLine::tr("With --import-recording: the platform preset the project is for "
                        "(default g-balance)."),
        CommandLine::tr("NAME"));
    const QCommandLineOption assessOption(
        u"assess"_s,
        CommandLine::tr("Assess the balance in the recording REC: the sway measures of the "
                        "centre of gravity (path length, velocity, RMS, range, 95 % ellipse and "
                        "ellipsoid, mean and median frequency), for the whole range and per "
                        "phase between its events."),
        CommandLine::tr("REC"));
    const QCommandLineOption compareOption(
        u"compare"_s,
        CommandLine::tr("With --assess: also assess REC2 and show the two side by side (say, "
                        "before and after training)."),
        CommandLine::tr("REC2"));
    const QCommandLineOption fromOption(
        u"from"_s,
        CommandLine::tr("With --assess: start the range at SECONDS of the recording's time "
                        "(default its start)."),
        CommandLine::tr("SECONDS"));
    const QCommandLineOption toOption(
        u"to"_s,
        CommandLine::tr("With --assess: end the range at SECONDS of the recording's time "
                        "(default its end)."),
        CommandLine::tr("SECONDS"));
    parser.addOptions(
        {planOption,   jsonOption,     policyOption,       totalTimeOption, shortestOption,
         exportOption, projectOption,  rateOption,         formatOption,    sceneOption,
         verifyOption, reportOption,   screenshotOption,   atOption,        importOption,
         outOption,    intervalOption, segmentTableOption, gainOption,      tiltGainOption,
         presetOption, assessOption,   compareOption,      fromOption,      toOption});
    parser.addPositionalArgument(
        u"PROJECT"_s,
        CommandLine::tr("A project file (.json). With no option, the window opens on it."),
        CommandLine::tr("[PROJECT]"));

    CommandLineRequest request;
    request.helpText = parser.helpText();
    const auto usageError = [&request](const QString &message) {
        request.action = Action::UsageError;
        request.error = message;
        return request;
    };

    if (!parser.parse(arguments))
        return usageError(parser.errorText());
    // addHelpOption() also adds --help-all, which only QCommandLineParser::process() would act on.
    if (parser.isSet(helpOption) || parser.isSet(u"help-all"_s)) {
        request.action = Action::Help;
        return request;
    }
    if (parser.isSet(versionOption)) {
        request.action = Action::Version;
        return request;
    }

    // `--verify --json FILE`: the parser takes "--json" as --verify's value; say so.
    for (const QCommandLineOption &option :
         {planOption,         policyOption, totalTimeOption, exportOption, projectOption,
          rateOption,         formatOption, sceneOption,     verifyOption, reportOption,
          screenshotOption,   atOption,     importOption,    outOption,    intervalOption,
          segmentTableOption, gainOption,   tiltGainOption,  presetOption, assessOption,
          compareOption,      fromOption,   toOption}) {
        if (parser.isSet(option) && parser.value(option).startsWith(u"--"_s))
            return usageError(
                CommandLine::tr("--%1 needs %2 right after it, got the option %3")
                    .arg(option.names().constFirst(), option.valueName(), parser.value(option)));
    }
    // QCommandLineParser keeps every value of an option given twice and value() returns the last:
    // `--at 2 --at 3` or `--assess A --assess B` would silently use one of them.
    for (const QString &name : parser.optionNames()) {
        const QStringList values = parser.values(name);
        if (values.size() > 1)
            return usageError(CommandLine::tr("--%1 is given %n times (%2); give it once", nullptr,
                                              static_cast<int>(values.size()))
                                  .arg(name, values.join(u", "_s)));
    }

    const QStringList positional = parser.positionalArguments();
    if (positional.size() > 1)
        return usageError(CommandLine::tr("one PROJECT file expected, got %n: %1", nullptr,
                                          static_cast<int>(positional.size()))
                              .arg(positional.join(QLatin1Char(' '))));
    request.projectPath = positional.value(0);

    if (parser.isSet(screenshotOption)) {
        const QStringList names = parser.optionNames();
        if (names.size() > 1 + names.count(u"at"_s))
            return usageError(CommandLine::tr("--screenshot OUT.png takes at most --at SECONDS "
                                              "and a PROJECT, and no other option"));
        request.outputPath = parser.value(screenshotOption);
        if (request.outputPath.isEmpty())
            return usageError(CommandLine::tr("--screenshot needs an output file"));
        if (parser.isSet(atOption)) {
            // QString::toDouble, as for --total-time: C locale, so "1,5" is an error, not 15.
            const QString text = parser.value(atOption);
            bool ok = false;
            const double seconds = text.toDouble(&ok);
            if (!ok || !std::isfinite(seconds) || seconds < 0.0)
                return usageError(
                    CommandLine::tr("--at: expected a time in seconds, 0 or more, got \"%1\"")
                        .arg(text));
            request.atSeconds = seconds;
        }
        request.action = Action::Screenshot;
        return request;
    }

    // Exactly one of the actions.
    // With --assess, --report names the assessment's report rather than being an action.
    const bool assessing = parser.isSet(assessOption);
    QStringList actions;
    for (const QCommandLineOption &option :
         {planOption, exportOption, verifyOption, reportOption, importOption, assessOption})
        if (parser.isSet(option) && !(assessing && option.names() == reportOption.names()))
            actions << u"--"_s + option.names().constFirst();
    if (actions.size() > 1)
        return usageError(CommandLine::tr("%1 cannot be combined").arg(actions.join(u", "_s)));
    const bool plan = parser.isSet(planOption);
    const bool exporting = parser.isSet(exportOption);
    const bool verifying = parser.isSet(verifyOption);
    const bool reporting = parser.isSet(reportOption) && !assessing;
    const bool importing = parser.isSet(importOption);
    const auto needs = [&](const QCommandLineOption &option, const QString &what) {
        return usageError(CommandLine::tr("--%1 needs %2").arg(option.names().constFirst(), what));
    };
    if (parser.isSet(jsonOption) && !plan && !verifying && !importing && !assessing)
        return needs(jsonOption, u"--plan, --verify, --import-recording or --assess"_s);
    if (parser.isSet(shortestOption) && !plan)
        return needs(shortestOption, u"--plan"_s);
    if (parser.isSet(atOption))
        return needs(atOption, u"--screenshot"_s);
    for (const QCommandLineOption &option : {policyOption, totalTimeOption})
        if (parser.isSet(option) && !plan && !exporting && !reporting)
            return needs(option, u"--plan, --export or --report"_s);
    for (const QCommandLineOption &option : {rateOption, formatOption, sceneOption})
        if (parser.isSet(option) && !exporting)
            return needs(option, u"--export"_s);
    if (parser.isSet(projectOption) && !exporting && !reporting)
        return needs(projectOption, u"--export or --report"_s);
    for (const QCommandLineOption &option :
         {outOption, intervalOption, gainOption, tiltGainOption, presetOption})
        if (parser.isSet(option) && !importing)
            return needs(option, u"--import-recording"_s);
    if (parser.isSet(segmentTableOption) && !importing && !assessing)
        return needs(segmentTableOption, u"--import-recording or --assess"_s);
    for (const QCommandLineOption &option : {compareOption, fromOption, toOption})
        if (parser.isSet(option) && !assessing)
            return needs(option, u"--assess"_s);

    if (actions.isEmpty()) {
        request.action = Action::Window;
        return request;
    }
    request.json = parser.isSet(jsonOption);
    request.findShortestTime = parser.isSet(shortestOption);

    // --segment-table, for --import-recording and --assess alike.
    if (parser.isSet(segmentTableOption)) {
        const QString name = parser.value(segmentTableOption);
        if (name == u"paper"_s)
            request.importSettings.fractions = planner::kPaperFractions;
        else if (name == u"de-leva"_s)
            request.importSettings.fractions = planner::kDeLevaFractions;
        else
            return usageError(CommandLine::tr("--segment-table: unknown table \"%1\", "
                                              "expected paper or de-leva")
                                  .arg(name));
    }
    if (assessing) {
        request.recordingPath = parser.value(assessOption);
        if (request.recordingPath.isEmpty())
            return usageError(CommandLine::tr("--assess needs a recording file"));
        if (!request.projectPath.isEmpty())
            return usageError(CommandLine::tr("--assess takes a recording and no PROJECT, got %1")
                                  .arg(request.projectPath));
        request.comparedPath = parser.value(compareOption);
        if (parser.isSet(compareOption) && request.comparedPath.isEmpty())
            return usageError(CommandLine::tr("--compare needs a recording file"));
        for (const auto &[option, seconds] : {std::pair{&fromOption, &request.fromSeconds},
                                              std::pair{&toOption, &request.toSeconds}}) {
            if (!parser.isSet(*option))
                continue;
            // QString::toDouble, as for --total-time: C locale, so "1,5" is an error, not 15.
            const QString text = parser.value(*option);
            bool ok = false;
            const double value = text.toDouble(&ok);
            if (!ok || !std::isfinite(value))
                return usageError(CommandLine::tr("--%1: expected a time in seconds, got \"%2\"")
                                      .arg(option->names().constFirst(), text));
            *seconds = value;
        }
        if (request.fromSeconds && request.toSeconds &&
            !(*request.toSeconds > *request.fromSeconds))
            return usageError(CommandLine::tr("--to %1 must be after --from %2")
                                  .arg(*request.toSeconds)
                                  .arg(*request.fromSeconds));
        if (parser.isSet(reportOption)) {
            request.outputPath = parser.value(reportOption);
            if (QFileInfo(request.outputPath).suffix().toLower() != u"pdf"_s)
                return usageError(
                    CommandLine::tr("--assess --report: OUT must end with .pdf, got \"%1\"")
                        .arg(request.outputPath));
        }
        request.action = Action::Assess;
        return request;
    }
    if (importing) {
        request.recordingPath = parser.value(importOption);
        if (request.recordingPath.isEmpty())
            return usageError(CommandLine::tr("--import-recording needs a recording file"));
        if (!request.projectPath.isEmpty())
            return usageError(CommandLine::tr("--import-recording writes the project given "
                                              "with --out and takes no PROJECT, got %1")
                                  .arg(request.projectPath));
        if (!parser.isSet(outOption))
            return needs(importOption, u"--out PROJECT"_s);
        request.outputPath = parser.value(outOption);
        if (request.outputPath.isEmpty())
            return usageError(CommandLine::tr("--out needs a file name"));
        if (QFileInfo(request.outputPath).absoluteFilePath() ==
            QFileInfo(request.recordingPath).absoluteFilePath())
            return usageError(CommandLine::tr("--out %1 is the recording itself; give another "
                                              "file for the project")
                                  .arg(request.outputPath));
        RecordingImportSettings &settings = request.importSettings;
        if (parser.isSet(intervalOption)) {
            // QString::toDouble, as for --total-time: C locale, so "1,5" is an error, not 15.
            const QString text = parser.value(intervalOption);
            bool ok = false;
            const double seconds = text.toDouble(&ok);
            if (!ok || !(seconds >= kImportMinIntervalS && seconds <= kImportMaxIntervalS))
                return usageError(
                    CommandLine::tr("--interval: expected seconds from %1 to %2, got \"%3\"")
                        .arg(kImportMinIntervalS)
                        .arg(kImportMaxIntervalS)
                        .arg(text));
            settings.intervalS = seconds;
        }
        for (const auto &[option, gain] : {std::pair{&gainOption, &settings.translationGain},
                                           std::pair{&tiltGainOption, &settings.tiltGain}}) {
            if (!parser.isSet(*option))
                continue;
            const QString text = parser.value(*option);
            bool ok = false;
            const double value = text.toDouble(&ok);
            if (!ok || !(value >= 0.0 && value <= kImportMaxGain))
                return usageError(CommandLine::tr("--%1: expected a gain from 0 to %2, got \"%3\"")
                                      .arg(option->names().constFirst())
                                      .arg(kImportMaxGain)
                                      .arg(text));
            *gain = value;
        }
        if (parser.isSet(presetOption)) {
            request.presetName = parser.value(presetOption);
            const QStringList known = presetNames();
            if (!known.contains(request.presetName))
                return usageError(CommandLine::tr("--preset: unknown preset \"%1\", expected %2")
                                      .arg(request.presetName, known.join(u", "_s)));
        }
        request.action = Action::ImportRecording;
        return request;
    }
    if (verifying) {
        if (!request.projectPath.isEmpty())
            return usageError(
                CommandLine::tr("--verify takes no PROJECT, got %1").arg(request.projectPath));
        request.motionPath = parser.value(verifyOption);
        request.action = Action::Verify;
        return request;
    }
    if (exporting || reporting) {
        const QString project = parser.value(projectOption);
        if (!request.projectPath.isEmpty() && !project.isEmpty())
            return usageError(CommandLine::tr("give the project once, with --project"));
        if (!project.isEmpty())
            request.projectPath = project;
        if (request.projectPath.isEmpty())
            return needs(exporting ? exportOption : reportOption, u"--project PROJECT"_s);
        request.outputPath = parser.value(exporting ? exportOption : reportOption);
        if (request.outputPath.isEmpty())
            return usageError(CommandLine::tr("--%1 needs an output file")
                                  .arg(exporting ? u"export"_s : u"report"_s));
    } else if (request.projectPath.isEmpty()) {
        return usageError(CommandLine::tr("--plan needs a PROJECT file"));
    }

    if (parser.isSet(policyOption)) {
        const QString name = parser.value(policyOption);
        planner::PolicyKind kind{};
        if (!planner::policyFromString(name.toStdString(), kind))
            return usageError(
                CommandLine::tr("--policy: unknown policy \"%1\", expected fixed, weighted, "
                                "min_speed or equal")
                    .arg(name));
        request.policy = kind;
    }
    if (parser.isSet(totalTimeOption)) {
        const QString text = parser.value(totalTimeOption);
        bool ok = false;
        const double seconds = text.toDouble(&ok);
        // The bounds of the project file's total_time_s.
        if (!ok || !std::isfinite(seconds) || seconds <= 0.0 || seconds > kMaxTotalTimeS)
            return usageError(CommandLine::tr("--total-time: expected a number of seconds above 0 "
                                              "and at most %1, got \"%2\"")
                                  .arg(kMaxTotalTimeS, 0, 'f', 0)
                                  .arg(text));
        request.totalTime = seconds;
    }

    if (reporting) {
        const QString suffix = QFileInfo(request.outputPath).suffix().toLower();
        if (suffix != u"png"_s && suffix != u"pdf"_s)
            return usageError(
                CommandLine::tr("--report: OUT must end with .png or .pdf, got \"%1\"")
                    .arg(request.outputPath));
        request.action = Action::Report;
        return request;
    }
    if (exporting) {
        if (parser.isSet(rateOption)) {
            const QString text = parser.value(rateOption);
            bool ok = false;
            const double rate = text.toDouble(&ok);
            if (!ok || !std::isfinite(rate) || rate < kMinSampleRateHz || rate > kMaxSampleRateHz)
                return usageError(
                    CommandLine::tr("--rate: expected a sample rate from %1 to %2 Hz, got \"%3\"")
                        .arg(kMinSampleRateHz)
                        .arg(kMaxSampleRateHz)
                        .arg(text));
            request.rateHz = rate;
        }
        const QString suffix = QFileInfo(request.outputPath).suffix().toLower();
        if (parser.isSet(formatOption)) {
            const QString name = parser.value(formatOption);
            if (name == u"motion"_s)
                request.format = ExportFormat::Motion;
            else if (name == u"csv"_s)
                request.format = ExportFormat::Csv;
            else if (name == u"gltf"_s)
                request.format = ExportFormat::Gltf;
            else
                return usageError(
                    CommandLine::tr("--format: unknown format \"%1\", expected motion, csv or gltf")
                        .arg(name));
        } else {
            request.format = exportFormatFromPath(request.outputPath);
        }
        if (request.format == ExportFormat::Gltf && suffix != u"glb"_s && suffix != u"gltf"_s)
            return usageError(
                CommandLine::tr("--format gltf: OUT must end with .glb (binary glTF) or "
                                ".gltf (text glTF), got \"%1\"")
                    .arg(request.outputPath));
        request.scenePath = parser.value(sceneOption);
        request.action = Action::Export;
        return request;
    }
    request.action = Action::Plan;
    return request;
}

} // namespace bs::app
