#include "widgets/summary_strip.h"

#include "widgets/chart_style.h"

#include <QEvent>
#include <QFrame>
#include <QGridLayout>
#include <QLabel>

#include <algorithm>
#include <cmath>

namespace bs::widgets {

namespace {

QString seconds(double s)
{
    return QString::number(s, 'f', 2);
}

QString jerkText(double j)
{
    return QString::number(j, 'e', 3); // the unit is in the field's title
}

const QColor kFeasibleColour(0, 100, 0);
const QColor kNearLimitColour(156, 90, 0); //!< amber, dark enough to read on the window colour

QString colourStyle(const QColor &c)
{
    return QStringLiteral("color: %1;").arg(c.name());
}

//! The largest share of a limit over the six cylinders, and whose it is (0-based).
struct Share
{
    double share = 0.0;
    int cylinder = 0;
};

Share largestShare(const planner::CylinderValues &values, const planner::CylinderValues &limits)
{
    Share worst{-1.0, 0};
    for (int j = 0; j < planner::kCylinders; ++j) {
        const double s = limits[j] > 0 ? values[j] / limits[j] : 0.0;
        if (s > worst.share)
            worst = {s, j};
    }
    return worst;
}

//! "69 % (L3)".
QString shareText(const Share &s)
{
    return SummaryStrip::tr("%1 % (L%2)").arg(std::lround(s.share * 100.0)).arg(s.cylinder + 1);
}

} // namespace

SummaryStrip::SummaryStrip(QWidget *parent)
    : QWidget(parent)
{
    auto *layout = new QGridLayout(this);
    layout->setContentsMargins(6, 4, 6, 4);
    layout->setHorizontalSpacing(18);
    layout->setVerticalSpacing(0);
    m_total =
        addField(QStringLiteral("total"), tr("Total time"), tr("The running time of the plan"));
    m_tMin = addField(QStringLiteral("tMin"), tr("T_min (velocity bound)"),
                      tr("The least total time the velocity limits allow (eq. 23); the "
                         "acceleration limits may need more"));
    m_jerk = addField(QStringLiteral("jerk"), tr("Jerk [mm\u00b2/s\u2075]"),
                      tr("Integral of the squared jerk over all cylinders (eq. 15), "
                         "mm\u00b2/s\u2075"));
    m_baseline = addField(QStringLiteral("baseline"), tr("Equal baseline"),
                          tr("The jerk of the ordinary spline with equal intervals and the same "
                             "total time"));
    m_ratio = addField(QStringLiteral("ratio"), tr("Ratio"),
                       tr("Jerk of the plan as a share of the baseline's"));
    m_verdict = addField(QStringLiteral("verdict"), tr("Verdict"),
                         tr("Whether every limit holds (checked exactly)"));
    m_velocity = addField(QStringLiteral("velocity"), tr("Largest |v|"),
                          tr("The largest speed of any cylinder as a share of its limit"));
    m_acceleration = addField(QStringLiteral("acceleration"), tr("Largest |a|"),
                              tr("The largest acceleration of any cylinder as a share of its "
                                 "limit"));
    for (QLabel *l : {m_ratio, m_verdict, m_velocity, m_acceleration})
        l->setProperty("baseToolTip", l->toolTip());
    clear();
    arrange();
}

QLabel *SummaryStrip::addField(const QString &objectName, const QString &name, const QString &tip)
{
    auto *grid = static_cast<QGridLayout *>(layout());
    const int column =
        grid->columnCount() == 1 && !grid->itemAtPosition(0, 0) ? 0 : grid->columnCount();
    auto *title = new QLabel(name);
    QFont small = title->font();
    small.setPointSizeF(small.pointSizeF() * 0.85);
    title->setFont(small);
    auto *value = new QLabel;
    value->setObjectName(objectName);
    QFont bold = value->font();
    bold.setBold(true);
    value->setFont(bold);
    value->setTextInteractionFlags(Qt::TextSelectableByMouse);
    title->setToolTip(tip);
    value->setToolTip(tip);
    grid->addWidget(title, 0, column);
    grid->addWidget(value, 1, column);
    m_fields.push_back({title, value});
    return value;
}

int SummaryStrip::rowsWidth(std::size_t perRow) const
{
    // Fields i, i + perRow, ... share a column: each column is as wide as its widest field.
    const auto *grid = static_cast<const QGridLayout *>(layout());
    int width = grid->contentsMargins().left() + grid->contentsMargins().right();
    for (std::size_t c = 0; c < perRow; ++c) {
        int column = 0;
        for (std::size_t i = c; i < m_fields.size(); i += perRow)
            column = std::max({column, m_fields[i].first->sizeHint().width(),
                               m_fields[i].second->sizeHint().width()});
        width += column + (c > 0 ? grid->horizontalSpacing() : 0);
    }
    return width;
}

void SummaryStrip::arrange()
{
    // One row of fields where they fit, else two or three (at 1024 px, with a long verdict, or
    // beside the 3D view), so that no value is ever cut off. The strip may be as narrow as its
    // three rows.
    const std::size_t n = m_fields.size();
    const int narrowest = rowsWidth((n + 2) / 3);
    if (minimumWidth() != narrowest)
        setMinimumWidth(narrowest);
    std::size_t perRow = (n + 2) / 3;
    for (std::size_t rows = 1; rows < 3; ++rows)
        if (rowsWidth((n + rows - 1) / rows) <= width()) {
            perRow = (n + rows - 1) / rows;
            break;
        }
    if (perRow == m_perRow)
        return;
    m_perRow = perRow;
    auto *grid = static_cast<QGridLayout *>(layout());
    for (int c = 0; c <= static_cast<int>(n); ++c)
        grid->setColumnStretch(c, 0);
    for (std::size_t i = 0; i < n; ++i) {
        const int row = 2 * static_cast<int>(i / perRow), column = static_cast<int>(i % perRow);
        grid->removeWidget(m_fields[i].first);
        grid->removeWidget(m_fields[i].second);
        grid->addWidget(m_fields[i].first, row, column);
        grid->addWidget(m_fields[i].second, row + 1, column);
    }
    grid->setColumnStretch(static_cast<int>(perRow), 1);
}

bool SummaryStrip::event(QEvent *event)
{
    // A value's new text (a label's updateGeometry) or a new width may need the other layout.
    if (event->type() == QEvent::LayoutRequest || event->type() == QEvent::Resize)
        arrange();
    return QWidget::event(event);
}

void SummaryStrip::clear(const QString &reason)
{
    for (QLabel *l : {m_total, m_tMin, m_jerk, m_baseline, m_ratio, m_velocity, m_acceleration})
        l->setText(QStringLiteral("\u2013"));
    m_verdict->setText(reason.isEmpty() ? tr("Not planned") : reason);
    for (QLabel *l : {m_ratio, m_verdict, m_velocity, m_acceleration}) {
        l->setStyleSheet(QString());
        l->setToolTip(l->property("baseToolTip").toString());
    }
}

void SummaryStrip::showResult(const planner::PlanResult &r, const planner::PlanInput &input)
{
    setOutOfDate(false);
    if (r.status == planner::PlanStatus::InputError || r.status == planner::PlanStatus::Cancelled ||
        r.spline.empty()) {
        clear(r.status == planner::PlanStatus::Cancelled ? tr("Cancelled") : tr("Not planned"));
        return;
    }
    m_total->setText(tr("%1 s").arg(seconds(r.totalTime)));
    m_tMin->setText(tr("%1 s").arg(seconds(r.tMin)));
    m_jerk->setText(jerkText(r.jerk));
    m_baseline->setText(jerkText(r.baselineJerk));
    for (QLabel *l : {m_ratio, m_verdict, m_velocity, m_acceleration}) {
        l->setStyleSheet(QString());
        l->setToolTip(l->property("baseToolTip").toString());
    }
    if (r.baselineJerk > 0) {
        const QString ratio = QString::number(100.0 * r.jerk / r.baselineJerk, 'f', 1);
        if (r.jerk > r.baselineJerk && r.policy == planner::PolicyKind::MinSpeed) {
            // eq. (21): the speed floor caps every interval, so the optimiser may not reach the
            // baseline's equal intervals.
            m_ratio->setText(tr("%1 % (interval caps bind)").arg(ratio));
            m_ratio->setToolTip(
                tr("The plan's jerk is above the equal baseline's: the min_speed policy caps every "
                   "interval so that each cylinder keeps its minimum speed (eq. 21), and where the "
                   "caps bind the plan cannot use the baseline's equal intervals."));
        } else if (r.jerk > r.baselineJerk && std::any_of(input.timing.begin(), input.timing.end(),
                                                          [](const planner::ViaPointTiming &t) {
                                                              return t.pinned() || t.bounded();
                                                          })) {
            m_ratio->setText(tr("%1 % (pins bind)").arg(ratio));
            m_ratio->setToolTip(
                tr("The plan's jerk is above the equal baseline's: the baseline keeps the holds "
                   "but not the pins and interval bounds, which the plan must meet."));
        } else if (r.jerk > r.baselineJerk) {
            m_ratio->setText(tr("%1 % (above the baseline)").arg(ratio));
            m_ratio->setToolTip(tr("The optimiser stopped at a plan with more jerk than the equal "
                                   "baseline of the same total time."));
        } else {
            m_ratio->setText(tr("%1 %").arg(ratio));
        }
    } else {
        m_ratio->setText(QStringLiteral("\u2013"));
    }
    // Against the true limits; with a margin, also against the limits it leaves, which the
    // near-limit verdict then watches.
    const planner::Limits &limits = m_trueLimits ? *m_trueLimits : input.limits;
    const double margin = m_limitUsePercent / 100.0;
    const Share trueVelocity = largestShare(r.maxVelocity, limits.velocity);
    const Share trueAcceleration = largestShare(r.maxAcceleration, limits.acceleration);
    const Share velocity = {trueVelocity.share / margin, trueVelocity.cylinder};
    const Share acceleration = {trueAcceleration.share / margin, trueAcceleration.cylinder};
    if (m_limitUsePercent < 100.0) {
        const QString percent = QString::number(m_limitUsePercent, 'g', 4);
        m_velocity->setText(tr("%1, %2 % of the %3 % margin")
                                .arg(shareText(trueVelocity))
                                .arg(std::lround(velocity.share * 100.0))
                                .arg(percent));
        m_acceleration->setText(tr("%1, %2 % of the %3 % margin")
                                    .arg(shareText(trueAcceleration))
                                    .arg(std::lround(acceleration.share * 100.0))
                                    .arg(percent));
    } else {
        m_velocity->setText(shareText(trueVelocity));
        m_acceleration->setText(shareText(trueAcceleration));
    }
    if (r.status != planner::PlanStatus::Ok) {
        m_verdict->setText(tr("\u2716 Infeasible"));
        m_verdict->setStyleSheet(colourStyle(chart_style::kInfeasibleColour));
        return;
    }
    const bool nearVelocity = velocity.share > kNearLimitShare;
    const bool nearAcceleration = acceleration.share > kNearLimitShare;
    if (!nearVelocity && !nearAcceleration) {
        m_verdict->setText(tr("\u2714 Feasible"));
        m_verdict->setStyleSheet(colourStyle(kFeasibleColour));
        return;
    }
    // Feasible, but with little headroom: name the cylinder and the quantity closest to its limit.
    const bool velocityWorse =
        nearVelocity && (!nearAcceleration || velocity.share >= acceleration.share);
    const Share &worst = velocityWorse ? velocity : acceleration;
    const int percent = static_cast<int>(std::lround(worst.share * 100.0));
    const int threshold = static_cast<int>(std::lround(kNearLimitShare * 100.0));
    // Short enough for the strip at 1024 px; the coloured field and the tooltip say more.
    m_verdict->setText(velocityWorse
                           ? tr("\u26a0 Near the |v| limit (L%1)").arg(worst.cylinder + 1)
                           : tr("\u26a0 Near the |a| limit (L%1)").arg(worst.cylinder + 1));
    m_verdict->setToolTip(
        velocityWorse
            ? tr("Feasible, but cylinder %1 reaches %2 % of its velocity limit (a warning above "
                 "%3 %).")
                  .arg(worst.cylinder + 1)
                  .arg(percent)
                  .arg(threshold)
            : tr("Feasible, but cylinder %1 reaches %2 % of its acceleration limit (a warning "
                 "above %3 %).")
                  .arg(worst.cylinder + 1)
                  .arg(percent)
                  .arg(threshold));
    m_verdict->setStyleSheet(colourStyle(kNearLimitColour));
    if (nearVelocity)
        m_velocity->setStyleSheet(colourStyle(kNearLimitColour));
    if (nearAcceleration)
        m_acceleration->setStyleSheet(colourStyle(kNearLimitColour));
}

void SummaryStrip::showSession(const std::vector<planner::SegmentPlan> &segments,
                               const std::vector<QString> &messages)
{
    // A session is no single spline of equal intervals under one velocity bound: each segment
    // is timed by its own policy, so T_min and the equal baseline say nothing about it.
    for (QLabel *l : {m_tMin, m_baseline, m_ratio})
        l->setText(QStringLiteral("\u2013"));
    int failed = 0, first = -1;
    for (std::size_t i = 0; i < segments.size(); ++i)
        if (segments[i].problem != planner::SegmentPlan::Problem::None) {
            ++failed;
            if (first < 0)
                first = static_cast<int>(i);
        }
    const int count = static_cast<int>(segments.size());
    if (failed == 0) {
        m_verdict->setToolTip(
            tr("Every one of the %n segments and the transitions between them planned within "
               "every limit.",
               nullptr, count));
        return;
    }
    m_verdict->setText(tr("✖ %1 of %n segments failed", nullptr, count).arg(failed));
    const std::size_t at = static_cast<std::size_t>(first);
    m_verdict->setToolTip(at < messages.size() ? messages[at] : QString());
    m_verdict->setStyleSheet(colourStyle(chart_style::kInfeasibleColour));
}

void SummaryStrip::setLimitMargin(const planner::Limits &trueLimits, double percent)
{
    m_trueLimits = trueLimits;
    m_limitUsePercent = std::clamp(percent, 1.0, 100.0);
}

QString SummaryStrip::stageName(planner::PlanStage stage)
{
    switch (stage) {
    case planner::PlanStage::FirstSolve:
        return tr("First solve");
    case planner::PlanStage::Refining:
        return tr("Refining");
    case planner::PlanStage::ShortestTimeSearch:
        return tr("Searching for the shortest time");
    }
    return {};
}

void SummaryStrip::showProgress(int evaluation, double objective, double worstViolation,
                                planner::PlanStage stage)
{
    m_verdict->setStyleSheet(QString());
    m_verdict->setText(tr("%1: step %2").arg(stageName(stage)).arg(evaluation));
    m_verdict->setToolTip(tr("Objective %1, worst limit excess %2 %")
                              .arg(QString::number(objective, 'g', 4),
                                   QString::number(100.0 * worstViolation, 'f', 1)));
}

void SummaryStrip::setOutOfDate(bool outOfDate)
{
    if (m_outOfDate == outOfDate)
        return;
    m_outOfDate = outOfDate;
    for (QLabel *l :
         {m_total, m_tMin, m_jerk, m_baseline, m_ratio, m_velocity, m_acceleration, m_verdict}) {
        l->setEnabled(!outOfDate);
        // A colour style would outshine the disabled grey: a green "Feasible" over a plan that
        // no longer matches the document looks current. It is put away until the plan is.
        if (outOfDate) {
            l->setProperty("liveStyle", l->styleSheet());
            l->setStyleSheet(QString());
        } else if (l->property("liveStyle").isValid()) {
            l->setStyleSheet(l->property("liveStyle").toString());
            l->setProperty("liveStyle", QVariant());
        }
    }
}

QString SummaryStrip::verdict() const
{
    return m_verdict->text();
}

} // namespace bs::widgets
