#include "command_line.h"

#include "model/project.h"
#include "planner/plan.h"

#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

using namespace Qt::StringLiterals;

namespace bs::app {

using planner::PlanStatus;
using planner::PolicyKind;
using Action = CommandLineRequest::Action;

namespace {

//! Violations listed in the human summary; the JSON always holds all of them.
constexpr int kMaxListedViolations = 20;
//! Up to this many intervals the summary lists each one, beyond it only their range.
constexpr std::size_t kMaxListedIntervals = 10;

int exitCode(ExitCode code)
{
    return static_cast<int>(code);
}

QString programName()
{
    const QString name = QCoreApplication::applicationName();
    return name.isEmpty() ? u"balance-studio"_s : name;
}

//! Messages from the model and the planner are one line already; this keeps it so.
QString oneLine(const QString &text)
{
    return text.simplified();
}

QString usageErrorLine(const QString &message)
{
    return oneLine(QCoreApplication::translate("CommandLine", "%1: %2 (see --help)")
                       .arg(programName(), message));
}

QString fixed(double value, int decimals)
{
    return QString::number(value, 'f', decimals);
}

QString scientific(double value)
{
    return QString::number(value, 'e', 3);
}

//! JSON has no NaN or infinity: those become null.
QJsonValue jsonNumber(double value)
{
    return std::isfinite(value) ? QJsonValue(value) : QJsonValue(QJsonValue::Null);
}

template <typename Values> QJsonArray jsonArray(const Values &values)
{
    QJsonArray array;
    for (double v : values)
        array.append(jsonNumber(v));
    return array;
}

//! Columns padded to their widest cell, two spaces apart; numeric columns right-aligned.
class Table
{
public:
    explicit Table(QList<bool> rightAligned)
        : m_rightAligned(std::move(rightAligned))
    {}

    void addRow(QStringList cells) { m_rows.append(std::move(cells)); }

    QString render() const
    {
        QList<qsizetype> widths(m_rightAligned.size(), 0);
        for (const QStringList &row : m_rows)
            for (qsizetype c = 0; c < row.size() && c < widths.size(); ++c)
                widths[c] = std::max(widths[c], row[c].size());
        QString text;
        for (const QStringList &row : m_rows) {
            QString line;
            for (qsizetype c = 0; c < row.size() && c < widths.size(); ++c) {
                if (c > 0)
                    line += u"  "_s;
                line += m_rightAligned[c] ? row[c].rightJustified(widths[c])
                                          : row[c].leftJustified(widths[c]);
            }
            while (line.endsWith(QLatin1Char(' ')))
                line.chop(1);
            text += line + QLatin1Char('\n');
        }
        return text;
    }

private:
    QList<bool> m_rightAligned;
    QList<QStringList> m_rows;
};

double percentOf(double value, double limit)
{
    return limit > 0.0 ? 100.0 * value / limit : std::numeric_limits<double>::quiet_NaN();
}

//! The planning step of --plan, with everything it needs to report on.
class PlanRun
{
    Q_DECLARE_TR_FUNCTIONS(CommandLine)

public:
    PlanRun(const CommandLineRequest &request, QTextStream &out, QTextStream &err)
        : m_request(request)
        , m_out(out)
        , m_err(err)
    {}

    int run()
    {
        QString error;
        std::optional<Project> project = loadProject(m_request.projectPath, &error);
        if (!project)
            return badInput(error);
        if (const QString usage = applyOverrides(*project); !usage.isEmpty())
            return badUsage(usage);
        std::optional<planner::PlanInput> input =
            toPlanInput(*project, m_request.projectPath, &error);
        if (!input)
            return badInput(error);

        const planner::PlanResult result = planner::plan(*input);
        switch (result.status) {
        case PlanStatus::Ok:
            report(*project, *input, result);
            return exitCode(ExitCode::Ok);
        case PlanStatus::Infeasible:
            report(*project, *input, result);
            m_err << infeasibleLine(result) << Qt::endl;
            return exitCode(ExitCode::Infeasible);
        case PlanStatus::InputError:
        case PlanStatus::Cancelled: // no cancel flag is passed; kept as an error for safety
            break;
        }
        const QString message = oneLine(
            tr("%1: %2").arg(m_request.projectPath, QString::fromStdString(result.message)));
        m_err << message << Qt::endl;
        if (m_request.json) {
            QJsonObject object = resultJson(*project, *input, result);
            object[u"status"_s] = u"error"_s;
            object[u"message"_s] = message;
            m_out << QJsonDocument(object).toJson(QJsonDocument::Indented);
        }
        return exitCode(ExitCode::BadInput);
    }

private:
    //! --policy and --total-time replace the project's. Returns why the combination cannot mean
    //! anything (a usage error), or an empty string.
    QString applyOverrides(Project &project) const
    {
        planner::TimePolicy &policy = project.policy;
        if (m_request.policy)
            policy.kind = *m_request.policy;
        const bool usesTotalTime =
            policy.kind == PolicyKind::Fixed || policy.kind == PolicyKind::Equal;
        if (m_request.totalTime) {
            if (!usesTotalTime)
                return tr("--total-time applies to the fixed and equal policies only, "
                          "but the policy is %1")
                    .arg(QLatin1String(planner::toString(policy.kind)));
            policy.totalTime = *m_request.totalTime;
        } else if (m_request.policy && usesTotalTime && !(policy.totalTime > 0.0)) {
            return tr("--policy %1 needs --total-time SECONDS: %2 gives no total time")
                .arg(QLatin1String(planner::toString(policy.kind)), m_request.projectPath);
        }
        return QString();
    }

    //! The planner's message names the worst violation and the smallest feasible total time.
    QString infeasibleLine(const planner::PlanResult &result) const
    {
        const QString reason = result.message.empty() ? tr("no plan within the limits")
                                                      : QString::fromStdString(result.message);
        return oneLine(tr("%1: %2").arg(m_request.projectPath, reason));
    }

    int badUsage(const QString &message)
    {
        m_err << usageErrorLine(message) << Qt::endl;
        return exitCode(ExitCode::BadUsage);
    }

    //! A file, JSON or validation error: the model's message already names file, field, value.
    int badInput(const QString &message)
    {
        const QString line = oneLine(message);
        m_err << line << Qt::endl;
        if (m_request.json) {
            QJsonObject object;
            object[u"status"_s] = u"error"_s;
            object[u"message"_s] = line;
            object[u"project_file"_s] = m_request.projectPath;
            m_out << QJsonDocument(object).toJson(QJsonDocument::Indented);
        }
        return exitCode(ExitCode::BadInput);
    }

    void report(const Project &project, const planner::PlanInput &input,
                const planner::PlanResult &result)
    {
        if (m_request.json)
            m_out << QJsonDocument(resultJson(project, input, result))
                         .toJson(QJsonDocument::Indented);
        else
            m_out << summary(project, input, result);
    }

    QJsonObject resultJson(const Project &project, const planner::PlanInput &input,
                           const planner::PlanResult &result) const
    {
        const bool ok = result.status == PlanStatus::Ok;
        const bool infeasible = result.status == PlanStatus::Infeasible;
        QJsonObject o;
        o[u"status"_s] = ok ? u"ok"_s : infeasible ? u"infeasible"_s : u"error"_s;
        o[u"message"_s] = QString::fromStdString(result.message);
        o[u"name"_s] = project.name;
        o[u"project_file"_s] = m_request.projectPath;
        o[u"via_points"_s] = static_cast<qint64>(input.viaPoints.size());
        o[u"policy"_s] = QLatin1String(planner::toString(result.policy));
        o[u"virtual_knots"_s] = QLatin1String(planner::toString(input.virtualKnots));
        o[u"total_time_s"_s] = jsonNumber(result.totalTime);
        o[u"t_min_s"_s] = jsonNumber(result.tMin);
        o[u"t_min_cylinder"_s] = result.tMinCylinder + 1;
        o[u"intervals_s"_s] = jsonArray(result.realIntervals);
        o[u"knot_times_s"_s] = jsonArray(result.spline.knots());
        o[u"jerk"_s] = jsonNumber(result.jerk);
        o[u"baseline_jerk"_s] = jsonNumber(result.baselineJerk);
        o[u"baseline_feasible"_s] = result.baselineFeasible;
        o[u"max_velocity_mm_s"_s] = jsonArray(result.maxVelocity);
        o[u"max_acceleration_mm_s2"_s] = jsonArray(result.maxAcceleration);
        o[u"velocity_limit_mm_s"_s] = jsonArray(input.limits.velocity);
        o[u"acceleration_limit_mm_s2"_s] = jsonArray(input.limits.acceleration);
        o[u"algorithm"_s] = QString::fromStdString(result.algorithm);
        o[u"windowed"_s] = result.windowed;
        o[u"iterations"_s] = result.evaluations;
        o[u"solve_ms"_s] = jsonNumber(result.solveMs);
        QJsonArray violations;
        for (const planner::Violation &v : result.violations) {
            QJsonObject item;
            item[u"cylinder"_s] = v.cylinder + 1;
            item[u"time_s"_s] = jsonNumber(v.time);
            item[u"quantity"_s] = QLatin1String(planner::toString(v.quantity));
            item[u"value"_s] = jsonNumber(v.value);
            item[u"limit"_s] = jsonNumber(v.limit);
            violations.append(item);
        }
        o[u"violations"_s] = violations;
        if (infeasible)
            o[u"min_feasible_time_s"_s] = jsonNumber(result.minFeasibleTime);
        return o;
    }

    QString summary(const Project &project, const planner::PlanInput &input,
                    const planner::PlanResult &result) const
    {
        const bool ok = result.status == PlanStatus::Ok;
        Table facts({false, false});
        facts.addRow({tr("Project"), project.name});
        facts.addRow({tr("File"), m_request.projectPath});
        facts.addRow({tr("Via points"), QString::number(input.viaPoints.size())});
        facts.addRow({tr("Policy"), policyText(input.policy, result.policy)});
        facts.addRow({tr("Virtual knots"), QLatin1String(planner::toString(input.virtualKnots))});
        facts.addRow({tr("Total time"), tr("%1 s").arg(fixed(result.totalTime, 3))});
        facts.addRow(
            {tr("T_min"),
             tr("%1 s (cylinder %2)").arg(fixed(result.tMin, 3)).arg(result.tMinCylinder + 1)});
        facts.addRow({tr("Intervals"), intervalsText(result.realIntervals)});
        facts.addRow({tr("Jerk"), tr("%1 mm^2/s^5").arg(scientific(result.jerk))});
        facts.addRow(
            {tr("Baseline jerk"), result.baselineFeasible
                                      ? tr("%1 mm^2/s^5 (equal intervals, within the limits)")
                                            .arg(scientific(result.baselineJerk))
                                      : tr("%1 mm^2/s^5 (equal intervals, outside the limits)")
                                            .arg(scientific(result.baselineJerk))});
        if (result.baselineJerk > 0.0)
            facts.addRow({tr("Jerk / baseline"), fixed(result.jerk / result.baselineJerk, 3)});
        facts.addRow({tr("Result"), ok ? tr("feasible") : tr("infeasible")});
        if (!ok && !result.message.empty())
            facts.addRow({tr("Reason"), QString::fromStdString(result.message)});
        if (!ok)
            facts.addRow({tr("Smallest feasible total time"),
                          std::isfinite(result.minFeasibleTime)
                              ? tr("%1 s").arg(fixed(result.minFeasibleTime, 3))
                              : tr("not found")});
        facts.addRow({tr("Algorithm"), QString::fromStdString(result.algorithm)});
        facts.addRow({tr("Evaluations"), QString::number(result.evaluations)});
        facts.addRow({tr("Solve time"), tr("%1 ms").arg(fixed(result.solveMs, 2))});

        Table cylinders({true, true, true, true, true, true, true});
        cylinders.addRow({tr("Cylinder"), tr("max |v| [mm/s]"), tr("limit [mm/s]"), tr("of limit"),
                          tr("max |a| [mm/s^2]"), tr("limit [mm/s^2]"), tr("of limit")});
        for (int j = 0; j < planner::kCylinders; ++j) {
            const double vLimit = input.limits.velocity[j];
            const double aLimit = input.limits.acceleration[j];
            cylinders.addRow(
                {QString::number(j + 1), fixed(result.maxVelocity[j], 1), fixed(vLimit, 1),
                 tr("%1 %").arg(fixed(percentOf(result.maxVelocity[j], vLimit), 1)),
                 fixed(result.maxAcceleration[j], 1), fixed(aLimit, 1),
                 tr("%1 %").arg(fixed(percentOf(result.maxAcceleration[j], aLimit), 1))});
        }

        QString text = facts.render() + QLatin1Char('\n') + cylinders.render();
        if (!result.violations.empty())
            text += QLatin1Char('\n') + violationsText(result.violations);
        return text;
    }

    static QString policyText(const planner::TimePolicy &policy, PolicyKind kind)
    {
        const QString name = QLatin1String(planner::toString(kind));
        if (kind != PolicyKind::Weighted)
            return name;
        return tr("%1 (time weight %2 1/s, jerk weight %3 s^5/mm^2)")
            .arg(name, QString::number(policy.timeWeight), QString::number(policy.jerkWeight));
    }

    static QString intervalsText(const std::vector<double> &intervals)
    {
        if (intervals.empty())
            return QString();
        if (intervals.size() <= kMaxListedIntervals) {
            QStringList values;
            for (double h : intervals)
                values.append(fixed(h, 3));
            return tr("%1 s").arg(values.join(QLatin1Char(' ')));
        }
        const auto [shortest, longest] = std::minmax_element(intervals.begin(), intervals.end());
        return tr("%n intervals from %1 s to %2 s", nullptr, static_cast<int>(intervals.size()))
            .arg(fixed(*shortest, 3), fixed(*longest, 3));
    }

    //! Translated name and unit of a violated quantity, for the human summary.
    static QString quantityName(planner::Quantity quantity)
    {
        switch (quantity) {
        case planner::Quantity::Position:
            return tr("position [mm]");
        case planner::Quantity::Velocity:
            return tr("velocity [mm/s]");
        case planner::Quantity::Acceleration:
            return tr("acceleration [mm/s^2]");
        case planner::Quantity::Interpolation:
            return tr("via point miss [mm]");
        case planner::Quantity::Continuity:
            return tr("continuity");
        case planner::Quantity::Boundary:
            return tr("boundary condition");
        }
        return QString();
    }

    static QString violationsText(const std::vector<planner::Violation> &violations)
    {
        Table table({true, true, false, true, true});
        table.addRow({tr("Cylinder"), tr("Time [s]"), tr("Quantity"), tr("Value"), tr("Limit")});
        const int listed = std::min(static_cast<int>(violations.size()), kMaxListedViolations);
        for (int k = 0; k < listed; ++k) {
            const planner::Violation &v = violations[k];
            table.addRow({QString::number(v.cylinder + 1), fixed(v.time, 3),
                          quantityName(v.quantity), fixed(v.value, 1), fixed(v.limit, 1)});
        }
        QString text = tr("Violations") + QLatin1Char('\n') + table.render();
        if (const int more = static_cast<int>(violations.size()) - listed; more > 0)
            text += tr("... and %n more", nullptr, more) + QLatin1Char('\n');
        return text;
    }

    const CommandLineRequest &m_request;
    QTextStream &m_out;
    QTextStream &m_err;
};

} // namespace

CommandLineRequest CommandLine::parse(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(
        tr("Balance Studio plans optimal-jerk motions for the six cylinders of the G-Balance "
           "training platform.\n\nExit status: 0 a feasible plan, 1 bad input, 2 bad usage, "
           "3 no feasible plan."));
    const QCommandLineOption helpOption = parser.addHelpOption();
    const QCommandLineOption versionOption = parser.addVersionOption();
    const QCommandLineOption planOption(u"plan"_s,
                                        tr("Plan PROJECT without a window and print a summary."));
    const QCommandLineOption jsonOption(
        u"json"_s, tr("With --plan: print one JSON object instead of the summary."));
    const QCommandLineOption policyOption(
        u"policy"_s,
        tr("With --plan: use the time policy KIND (fixed, weighted, min_speed or equal) instead "
           "of the project's."),
        tr("KIND"));
    const QCommandLineOption totalTimeOption(
        u"total-time"_s,
        tr("With --plan: the total time in seconds for the fixed and equal policies, instead of "
           "the project's."),
        tr("SECONDS"));
    parser.addOptions({planOption, jsonOption, policyOption, totalTimeOption});
    parser.addPositionalArgument(u"PROJECT"_s, tr("A project file (.json)."), tr("[PROJECT]"));

    CommandLineRequest request;
    request.helpText = parser.helpText();
    request.usageText =
        tr("Usage: %1 --plan PROJECT [--json] [--policy KIND] [--total-time SECONDS]\n"
           "Plans the project's motion without a window and prints a summary; "
           "%1 --help lists every option.")
            .arg(programName());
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

    const QStringList positional = parser.positionalArguments();
    if (positional.size() > 1)
        return usageError(tr("one PROJECT file expected, got %n: %1", nullptr,
                             static_cast<int>(positional.size()))
                              .arg(positional.join(QLatin1Char(' '))));
    request.projectPath = positional.value(0);

    if (!parser.isSet(planOption)) {
        for (const QCommandLineOption &option : {jsonOption, policyOption, totalTimeOption})
            if (parser.isSet(option))
                return usageError(tr("--%1 needs --plan").arg(option.names().constFirst()));
        request.action = Action::OpenWindow;
        return request;
    }
    if (request.projectPath.isEmpty())
        return usageError(tr("--plan needs a PROJECT file"));
    request.json = parser.isSet(jsonOption);

    if (parser.isSet(policyOption)) {
        const QString name = parser.value(policyOption);
        PolicyKind kind{};
        if (!planner::policyFromString(name.toStdString(), kind))
            return usageError(
                tr("--policy: unknown policy \"%1\", expected fixed, weighted, min_speed or equal")
                    .arg(name));
        request.policy = kind;
    }
    if (parser.isSet(totalTimeOption)) {
        const QString text = parser.value(totalTimeOption);
        bool ok = false;
        const double seconds = text.toDouble(&ok);
        if (!ok || !std::isfinite(seconds) || seconds <= 0.0)
            return usageError(
                tr("--total-time: expected a positive number of seconds, got \"%1\"").arg(text));
        request.totalTime = seconds;
    }
    request.action = Action::Plan;
    return request;
}

int CommandLine::run(const CommandLineRequest &request, QTextStream &out, QTextStream &err)
{
    switch (request.action) {
    case Action::Help:
        out << request.helpText;
        return exitCode(ExitCode::Ok);
    case Action::Version:
        out << programName() << QLatin1Char(' ') << QCoreApplication::applicationVersion()
            << Qt::endl;
        return exitCode(ExitCode::Ok);
    case Action::UsageError:
        err << usageErrorLine(request.error) << Qt::endl;
        return exitCode(ExitCode::BadUsage);
    case Action::OpenWindow:
        // The window is a later issue; until then a bare invocation shows how to plan.
        err << request.usageText << Qt::endl;
        return exitCode(ExitCode::BadUsage);
    case Action::Plan:
        break;
    }
    return PlanRun(request, out, err).run();
}

int CommandLine::run(const QStringList &arguments, QTextStream &out, QTextStream &err)
{
    return run(parse(arguments), out, err);
}

} // namespace bs::app
