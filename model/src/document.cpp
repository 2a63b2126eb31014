#include "model/document.h"

#include "model/cell_value.h"
#include "model/commands.h"
#include "model/scene_link.h"

#include "input_file.h"
#include "project_reader.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLocale>
#include <QRegularExpression>
#include <QUndoStack>

#include <algorithm>
#include <cmath>
#include <limits>

namespace bs {

namespace {

QString columnName(ViaPointSpace space, int column)
{
    static const char *const workspace[] = {"x", "y", "z", "roll", "pitch", "yaw"};
    if (space == ViaPointSpace::Joint)
        return QStringLiteral("L%1").arg(column + 1);
    return QString::fromLatin1(workspace[column]);
}

//! Splits one line of spreadsheet text by `separator` (a null char: by white space).
QStringList splitFields(const QString &line, QChar separator)
{
    if (separator.isNull())
        return line.split(QRegularExpression(QStringLiteral("\\s+")), Qt::SkipEmptyParts);
    QStringList fields = line.split(separator);
    for (QString &field : fields)
        field = field.trimmed();
    while (!fields.isEmpty() && fields.constLast().isEmpty())
        fields.removeLast();
    return fields;
}

std::optional<ViaPointSpace> spaceOfHeader(const QStringList &fields)
{
    if (fields.size() < 6)
        return std::nullopt;
    auto names = [&](ViaPointSpace space) {
        for (int c = 0; c < 6; ++c) {
            // "x [mm]", "L1 (mm)", "roll_deg": the name is the first word.
            const QString word =
                fields[c].section(QRegularExpression(QStringLiteral("[^A-Za-z0-9]")), 0, 0);
            if (word.compare(columnName(space, c), Qt::CaseInsensitive) != 0)
                return false;
        }
        return true;
    };
    if (names(ViaPointSpace::Workspace))
        return ViaPointSpace::Workspace;
    if (names(ViaPointSpace::Joint))
        return ViaPointSpace::Joint;
    return std::nullopt;
}

//! The scene with its cues renumbered: cue at via point v (1-based) moves to newIndex[v - 1] + 1;
//! cues of deleted via points (-1) are dropped.
std::optional<SceneLink> renumberCues(const std::optional<SceneLink> &scene,
                                      const std::vector<int> &newIndex)
{
    if (!scene)
        return scene;
    SceneLink link = *scene;
    link.cues.clear();
    for (const SceneCue &cue : scene->cues) {
        if (cue.time) {
            link.cues.push_back(cue); // tied to a time, not to a via point
            continue;
        }
        const int old = cue.viaPoint - 1;
        const int now = old >= 0 && old < static_cast<int>(newIndex.size()) ? newIndex[old] : -1;
        if (now < 0)
            continue;
        SceneCue moved = cue;
        moved.viaPoint = now + 1;
        link.cues.push_back(moved);
    }
    return link;
}

//! `scene` (an absolute path) relative to the folder of `projectPath`, as a project file keeps it.
QString relativeScenePath(const QString &scene, const QString &projectPath)
{
    return QDir::fromNativeSeparators(QFileInfo(projectPath).absoluteDir().relativeFilePath(scene));
}

QString spaceColumns(ViaPointSpace space)
{
    return space == ViaPointSpace::Joint ? QStringLiteral("L1-L6")
                                         : QStringLiteral("x, y, z, roll, pitch, yaw");
}

QString noScriptMessage()
{
    return QCoreApplication::translate("bs::Document",
                                       "this session has no script here: select a via-points "
                                       "segment first");
}

//! newIndex for `count` rows inserted before `position` into `size` rows.
std::vector<int> afterInsert(int size, int position, int count)
{
    std::vector<int> newIndex(size);
    for (int i = 0; i < size; ++i)
        newIndex[i] = i < position ? i : i + count;
    return newIndex;
}

} // namespace

Document::Document(QObject *parent)
    : QObject(parent)
    , m_undoStack(new QUndoStack(this))
{
    connect(m_undoStack, &QUndoStack::cleanChanged, this, &Document::cleanChanged);
}

Document::~Document() = default;

QString Document::displayName() const
{
    if (!m_filePath.isEmpty())
        return QFileInfo(m_filePath).fileName();
    if (!m_project.name.isEmpty())
        return m_project.name;
    return QCoreApplication::translate("bs::Document", "Untitled");
}

bool Document::isClean() const
{
    return m_undoStack->isClean();
}

std::optional<Project> Document::newProject(const QString &preset, QString *error)
{
    auto platform = loadPreset(preset, error);
    if (!platform)
        return std::nullopt;
    Project project;
    project.platform = *platform;
    project.space = ViaPointSpace::Workspace;
    project.viaPoints = {Row{0, 0, 0, 0, 0, 0}, Row{0, 0, 20, 0, 0, 0}};
    project.policy.kind = planner::PolicyKind::Fixed;
    project.policy.totalTime = 4.0;
    return project;
}

void Document::reset(Project project, const QString &filePath)
{
    emit aboutToBeReset();
    m_project = std::move(project);
    const bool wasSession = m_activeSegment != -1;
    m_activeSegment = -1;
    m_undoStack->clear();
    m_undoStack->setClean();
    const bool pathChanged = m_filePath != filePath;
    m_filePath = filePath;
    ++m_generation;
    emit viaPointsReset();
    emit platformChanged();
    emit timePolicyChanged();
    emit boundaryChanged();
    emit sceneChanged();
    emit segmentsChanged();
    if (wasSession)
        emit activeSegmentChanged(-1);
    if (pathChanged)
        emit filePathChanged(m_filePath);
    emit cleanChanged(true);
    emit changed();
}

bool Document::load(const QString &path, QString *error)
{
    auto project = loadProject(path, error);
    if (!project)
        return false;
    reset(std::move(*project), path);
    return true;
}

bool Document::save(const QString &path, QString *error)
{
    Project project = m_project;
    if (project.scene && QDir::isRelativePath(project.scene->file)) {
        // Relative to the folder of the file it is saved in: rebased onto the new folder.
        project.scene->file = relativeScenePath(resolveScenePath(*project.scene, m_filePath), path);
    }
    // The earthquake records and vehicle recordings too (resolved as the scene file is).
    for (std::size_t i = 0; i < project.segments.size(); ++i) {
        const IndexedSegment kept = toHistory(static_cast<int>(i), project.segments[i]);
        Segment &segment = project.segments[i];
        if (kept.recordRelative)
            segment.generator.recordFile =
                relativeScenePath(kept.segment.generator.recordFile, path);
        if (kept.recordingRelative)
            segment.washout.recordingFile =
                relativeScenePath(kept.segment.washout.recordingFile, path);
    }
    if (!saveProject(project, path, error))
        return false;
    if (project.scene != m_project.scene) {
        // The same file under another name: not an edit, so no undo step and no new generation.
        m_project.scene = project.scene;
        emit sceneChanged();
    }
    for (std::size_t i = 0; i < project.segments.size(); ++i) {
        if (project.segments[i] != m_project.segments[i]) {
            m_project.segments[i] = project.segments[i];
            emit segmentChanged(static_cast<int>(i));
        }
    }
    if (m_filePath != path) {
        m_filePath = path;
        emit filePathChanged(m_filePath);
    }
    m_undoStack->setClean();
    return true;
}

std::optional<std::vector<Row>> Document::parseRows(const QString &text, ViaPointSpace space,
                                                    QString *error,
                                                    std::optional<ViaPointSpace> *headerSpace)
{
    auto fail = [&](const QString &message) -> std::optional<std::vector<Row>> {
        if (error)
            *error = message;
        return std::nullopt;
    };
    QChar separator;
    if (text.contains(QLatin1Char('\t')))
        separator = QLatin1Char('\t');
    else if (text.contains(QLatin1Char(';')))
        separator = QLatin1Char(';');
    else if (text.contains(QLatin1Char(',')))
        separator = QLatin1Char(',');

    std::vector<Row> rows;
    const QStringList lines = text.split(QRegularExpression(QStringLiteral("\r\n|\r|\n")));
    bool first = true;
    for (qsizetype l = 0; l < lines.size(); ++l) {
        const QString line = lines[l].trimmed();
        if (line.isEmpty())
            continue;
        const QStringList fields = splitFields(line, separator);
        std::vector<double> values;
        qsizetype bad = -1;
        for (qsizetype c = 0; c < fields.size(); ++c) {
            const auto v = parseNumber(fields[c]);
            if (!v) {
                bad = c;
                break;
            }
            values.push_back(*v);
        }
        if (bad >= 0 && first) {
            first = false;
            const auto named = spaceOfHeader(fields);
            if (named)
                space = *named;
            if (headerSpace)
                *headerSpace = named;
            continue; // a header line
        }
        first = false;
        if (bad >= 0) {
            return fail(QCoreApplication::translate("bs::Document",
                                                    "line %1, column %2: not a number, got \"%3\"")
                            .arg(l + 1)
                            .arg(bad + 1)
                            .arg(fields[bad].left(40)));
        }
        if (values.size() != 6) {
            return fail(
                QCoreApplication::translate("bs::Document", "line %1: expected 6 values, got %2")
                    .arg(l + 1)
                    .arg(values.size()));
        }
        for (int c = 0; c < planner::kCylinders; ++c) {
            if (const QString problem = cellRangeProblem(values[c], space, c); !problem.isEmpty()) {
                return fail(QCoreApplication::translate("bs::Document", "line %1, column %2: %3")
                                .arg(l + 1)
                                .arg(c + 1)
                                .arg(problem));
            }
        }
        Row row;
        std::copy(values.begin(), values.end(), row.begin());
        rows.push_back(row);
    }
    if (rows.empty())
        return fail(QCoreApplication::translate(
            "bs::Document", "no via points found: expected lines of 6 numbers"));
    return rows;
}

bool Document::setCell(int row, int column, double value)
{
    if (row < 0 || row >= static_cast<int>(viaPoints().size()) || column < 0 ||
        column >= planner::kCylinders || !cellRange(m_project.space, column).contains(value))
        return false;
    const double before = viaPoints()[row][column];
    if (before == value)
        return true;
    auto *command = new EditCellCommand(this, row, column, before, value);
    command->setText(QCoreApplication::translate("bs::Document", "Edit %1 of via point %2")
                         .arg(columnName(m_project.space, column))
                         .arg(row + 1));
    m_undoStack->push(command);
    return true;
}

planner::ViaPointTiming Document::timing(int row) const
{
    if (row < 0 || row >= static_cast<int>(timings().size()))
        return {};
    return timings()[row];
}

bool Document::setTiming(int row, const planner::ViaPointTiming &timing)
{
    if (row < 0 || row >= static_cast<int>(viaPoints().size()) || !timingInRange(timing))
        return false;
    const planner::ViaPointTiming before = this->timing(row);
    if (before == timing)
        return true;
    // Named for what changed; several at once (a paste of timing) is a change of the timing.
    const int changedFields =
        (before.pinned() != timing.pinned() ||
         (timing.pinned() && before.arrival != timing.arrival)) +
        (before.hold != timing.hold) +
        (before.minInterval != timing.minInterval || before.maxInterval != timing.maxInterval);
    QString text;
    if (changedFields > 1)
        text = QCoreApplication::translate("bs::Document", "Change the timing of via point %1")
                   .arg(row + 1);
    else if (timing.pinned() && (!before.pinned() || before.arrival != timing.arrival))
        text = QCoreApplication::translate("bs::Document", "Pin via point %1 at %2 s")
                   .arg(row + 1)
                   .arg(QLocale().toString(timing.arrival, 'g', 10));
    else if (before.pinned() && !timing.pinned())
        text = QCoreApplication::translate("bs::Document", "Clear the pin of via point %1")
                   .arg(row + 1);
    else if (before.hold != timing.hold)
        text = timing.held()
                   ? QCoreApplication::translate("bs::Document", "Hold at via point %1 for %2 s")
                         .arg(row + 1)
                         .arg(QLocale().toString(timing.hold, 'g', 10))
                   : QCoreApplication::translate("bs::Document", "Remove the hold at via point %1")
                         .arg(row + 1);
    else
        text = QCoreApplication::translate("bs::Document",
                                           "Change the interval bounds after via point %1")
                   .arg(row + 1);
    m_undoStack->push(new EditTimingCommand(this, {{row, before, timing}}, text));
    return true;
}

bool Document::clearPins(const QList<int> &rows)
{
    QList<int> sorted = rows;
    std::sort(sorted.begin(), sorted.end());
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    std::vector<EditTimingCommand::Change> changes;
    for (int r : sorted) {
        const planner::ViaPointTiming before = timing(r);
        if (!before.pinned())
            continue;
        planner::ViaPointTiming after = before;
        after.arrival = std::numeric_limits<double>::quiet_NaN();
        changes.push_back({r, before, after});
    }
    if (changes.empty())
        return false;
    const QString text =
        changes.size() == 1
            ? QCoreApplication::translate("bs::Document", "Clear the pin of via point %1")
                  .arg(changes.front().row + 1)
            : QCoreApplication::translate("bs::Document", "Clear %n pins", nullptr,
                                          static_cast<int>(changes.size()));
    m_undoStack->push(new EditTimingCommand(this, std::move(changes), text));
    return true;
}

void Document::insertRows(int position, const std::vector<Row> &rows, const QString &description)
{
    if (rows.empty() || !rowsEditable())
        return;
    position = std::clamp(position, 0, static_cast<int>(viaPoints().size()));
    const QString text =
        !description.isEmpty()
            ? description
            : (rows.size() == 1
                   ? QCoreApplication::translate("bs::Document", "Insert a via point")
                   : QCoreApplication::translate("bs::Document", "Insert %n via points", nullptr,
                                                 static_cast<int>(rows.size())));
    const int size = static_cast<int>(viaPoints().size());
    pushRowEdit(new InsertRowsCommand(this, position, rows, text),
                afterInsert(size, position, static_cast<int>(rows.size())));
}

void Document::duplicateRows(const QList<int> &rows)
{
    QList<int> sorted = rows;
    std::sort(sorted.begin(), sorted.end());
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    std::vector<Row> copies;
    for (int r : sorted)
        if (r >= 0 && r < static_cast<int>(viaPoints().size()))
            copies.push_back(viaPoints()[r]);
    if (copies.empty())
        return;
    insertRows(sorted.constLast() + 1, copies,
               (copies.size() == 1
                    ? QCoreApplication::translate("bs::Document", "Duplicate a via point")
                    : QCoreApplication::translate("bs::Document", "Duplicate %n via points",
                                                  nullptr, static_cast<int>(copies.size()))));
}

bool Document::removeRows(const QList<int> &rows)
{
    QList<int> sorted;
    const int size = static_cast<int>(viaPoints().size());
    for (int r : rows)
        if (r >= 0 && r < size)
            sorted << r;
    std::sort(sorted.begin(), sorted.end());
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    if (sorted.isEmpty() || size - sorted.size() < 2)
        return false;
    std::vector<RowBlock> blocks;
    const bool timed = !timings().empty();
    for (int r : sorted) {
        if (blocks.empty() ||
            blocks.back().first + static_cast<int>(blocks.back().rows.size()) != r)
            blocks.push_back({r, {}, {}});
        blocks.back().rows.push_back(viaPoints()[r]);
        if (timed)
            blocks.back().timing.push_back(timings()[r]);
    }
    std::vector<int> newIndex(size);
    for (int i = 0, removed = 0; i < size; ++i) {
        if (removed < sorted.size() && sorted[removed] == i) {
            newIndex[i] = -1;
            ++removed;
        } else {
            newIndex[i] = i - removed;
        }
    }
    pushRowEdit(new RemoveRowsCommand(
                    this, std::move(blocks),
                    (sorted.size() == 1
                         ? QCoreApplication::translate("bs::Document", "Delete a via point")
                         : QCoreApplication::translate("bs::Document", "Delete %n via points",
                                                       nullptr, static_cast<int>(sorted.size())))),
                newIndex);
    return true;
}

bool Document::moveRows(int first, int count, int delta)
{
    const int size = static_cast<int>(viaPoints().size());
    if ((delta != -1 && delta != 1) || count < 1 || first < 0 || first + count > size ||
        first + delta < 0 || first + count + delta > size)
        return false;
    // The block moves by delta; the row it passes takes the other end of the block's place.
    std::vector<int> newIndex(size);
    for (int i = 0; i < size; ++i)
        newIndex[i] = i;
    for (int i = first; i < first + count; ++i)
        newIndex[i] = i + delta;
    newIndex[delta < 0 ? first - 1 : first + count] = delta < 0 ? first + count - 1 : first;
    pushRowEdit(
        new MoveRowsCommand(
            this, first, count, delta,
            delta < 0
                ? (count == 1 ? QCoreApplication::translate("bs::Document", "Move a via point up")
                              : QCoreApplication::translate("bs::Document", "Move %n via points up",
                                                            nullptr, count))
                : (count == 1 ? QCoreApplication::translate("bs::Document", "Move a via point down")
                              : QCoreApplication::translate(
                                    "bs::Document", "Move %n via points down", nullptr, count))),
        newIndex);
    return true;
}

bool Document::pasteRows(int position, const QString &text, QString *error)
{
    if (!rowsEditable()) {
        if (error)
            *error = noScriptMessage();
        return false;
    }
    const auto rows = parseRows(text, m_project.space, error);
    if (!rows)
        return false;
    insertRows(position, *rows,
               (rows->size() == 1
                    ? QCoreApplication::translate("bs::Document", "Paste a via point")
                    : QCoreApplication::translate("bs::Document", "Paste %n via points", nullptr,
                                                  static_cast<int>(rows->size()))));
    return true;
}

bool Document::importCsv(const QString &path, QString *error)
{
    if (!rowsEditable()) {
        if (error)
            *error = noScriptMessage();
        return false;
    }
    const auto data = detail::readInputFile(path, detail::kMaxProjectBytes, error);
    if (!data)
        return false;
    std::optional<ViaPointSpace> headerSpace;
    QString problem;
    const auto rows = parseRows(QString::fromUtf8(*data), m_project.space, &problem, &headerSpace);
    if (!rows || rows->size() < 2) {
        if (error) {
            *error = rows
                         ? QCoreApplication::translate("bs::Document",
                                                       "%1: at least 2 via points are needed")
                               .arg(path)
                         : QCoreApplication::translate("bs::Document", "%1: %2").arg(path, problem);
        }
        return false;
    }
    const ViaPointSpace space = headerSpace.value_or(m_project.space);
    if (space != m_project.space && !m_project.segments.empty()) {
        // The space is the whole session's: the other segments' rows would change meaning.
        if (error)
            *error = QCoreApplication::translate("bs::Document",
                                                 "%1: the columns are %2, but this session's via "
                                                 "points are %3; a session has one kind of via "
                                                 "points")
                         .arg(QFileInfo(path).fileName(), spaceColumns(space),
                              spaceColumns(m_project.space));
        return false;
    }
    if (space == m_project.space && *rows == viaPoints())
        return true;
    // Cues keep their via point numbers; those beyond the new rows go.
    const int size = static_cast<int>(viaPoints().size());
    const int count = static_cast<int>(rows->size());
    std::vector<int> newIndex(size);
    for (int i = 0; i < size; ++i)
        newIndex[i] = i < count ? i : -1;
    pushRowEdit(new ReplaceViaPointsCommand(this, space, *rows,
                                            QCoreApplication::translate("bs::Document", "Import %1")
                                                .arg(QFileInfo(path).fileName())),
                newIndex);
    return true;
}

template <typename T>
void Document::pushValueEdit(void (Document::*apply)(const T &), const T &before, const T &after,
                             EditKey key, const QString &text)
{
    if (after == before)
        return;
    m_undoStack->push(new SetValueCommand<T>(this, apply, before, after, key, text));
}

void Document::pushRowEdit(QUndoCommand *command, const std::vector<int> &newIndex)
{
    const std::optional<SceneLink> scene = renumberCues(m_project.scene, newIndex);
    // Only the cues: a child holding the whole link would undo a later rebase of its file.
    if (m_activeSegment == -1 && scene != m_project.scene) {
        new SetValueCommand<std::vector<SceneCue>>(this, &Document::applyCues,
                                                   m_project.scene->cues, scene->cues,
                                                   EditKey::None, command->text(), command);
    }
    m_undoStack->push(command); // applyCues says which cues went
}

void Document::setTimePolicy(const planner::TimePolicy &policy, EditKey key)
{
    QString text;
    switch (key) {
    case EditKey::TotalTime:
        text = QCoreApplication::translate("bs::Document", "Change the total time");
        break;
    case EditKey::Weights:
        text = QCoreApplication::translate("bs::Document", "Change faster or smoother");
        break;
    default:
        text = QCoreApplication::translate("bs::Document", "Change the time policy");
        break;
    }
    pushValueEdit(&Document::applyTimePolicy,
                  ScriptValue<planner::TimePolicy>{m_activeSegment, timePolicy()},
                  ScriptValue<planner::TimePolicy>{m_activeSegment, policy}, key, text);
}

void Document::setVirtualKnots(planner::VirtualKnots knots)
{
    pushValueEdit(
        &Document::applyVirtualKnots,
        ScriptValue<planner::VirtualKnots>{m_activeSegment, virtualKnots()},
        ScriptValue<planner::VirtualKnots>{m_activeSegment, knots}, EditKey::None,
        knots == planner::VirtualKnots::Optimized
            ? QCoreApplication::translate("bs::Document", "Optimise the virtual knots")
            : QCoreApplication::translate("bs::Document", "Virtual knots at the midpoints"));
}

void Document::setPlatform(const PlatformSpec &platform, EditKey key)
{
    PlatformSpec sameMargin = platform;
    sameMargin.limitUsePercent = m_project.platform.limitUsePercent;
    const QString text =
        key == EditKey::MinSpeed
            ? QCoreApplication::translate("bs::Document", "Change the minimum speed")
        : sameMargin == m_project.platform
            ? QCoreApplication::translate("bs::Document", "Change the limit margin to %1 %")
                  .arg(QLocale().toString(platform.limitUsePercent, 'g', 4))
            : QCoreApplication::translate("bs::Document", "Change the platform");
    pushValueEdit(&Document::applyPlatform, m_project.platform, platform, key, text);
}

void Document::setBoundary(const planner::Boundary &boundary)
{
    pushValueEdit(
        &Document::applyBoundary, m_project.boundary, boundary, EditKey::None,
        QCoreApplication::translate("bs::Document", "Change the start and end conditions"));
}

bool Document::setScene(const std::optional<SceneLink> &scene)
{
    // Cues tied to via points are the top-level script's; a session has cues at times only.
    const int viaPoints =
        m_project.segments.empty() ? static_cast<int>(m_project.viaPoints.size()) : 0;
    if (scene && std::any_of(scene->cues.begin(), scene->cues.end(), [&](const SceneCue &cue) {
            return cue.time ? !(*cue.time >= 0.0 && *cue.time <= kMaxTimingS)
                            : cue.viaPoint < 1 || cue.viaPoint > viaPoints;
        }))
        return false; // the file could not be opened again
    const QString text =
        !scene ? QCoreApplication::translate("bs::Document", "Remove the VR scene link")
        : !m_project.scene
            ? QCoreApplication::translate("bs::Document", "Link the VR scene")
            : QCoreApplication::translate("bs::Document", "Change the VR scene link");
    pushValueEdit(&Document::applyScene, toHistory(m_project.scene), toHistory(scene),
                  EditKey::None, text);
    return true;
}

Segment Document::newSegment(SegmentKind kind) const
{
    Segment segment;
    segment.kind = kind;
    switch (kind) {
    case SegmentKind::ViaPoints: {
        segment.name = QCoreApplication::translate("bs::Document", "Via points");
        Row home{0, 0, 0, 0, 0, 0};
        Row up{0, 0, 20, 0, 0, 0};
        if (m_project.space == ViaPointSpace::Joint) {
            const planner::Geometry &geometry = m_project.platform.geometry;
            const planner::CylinderValues low = planner::legLengths(geometry, poseFromRow(home));
            const planner::CylinderValues high = planner::legLengths(geometry, poseFromRow(up));
            std::copy(low.begin(), low.end(), home.begin());
            std::copy(high.begin(), high.end(), up.begin());
        }
        segment.script.viaPoints = {home, up};
        segment.script.policy.kind = planner::PolicyKind::Fixed;
        segment.script.policy.totalTime = 4.0;
        break;
    }
    case SegmentKind::Hold:
        segment.name = QCoreApplication::translate("bs::Document", "Hold");
        break;
    case SegmentKind::Generator:
        segment.name = QCoreApplication::translate("bs::Document", "Generator");
        segment.generator.sine.components = {planner::SineComponent{}};
        break;
    case SegmentKind::Washout:
        segment.name = QCoreApplication::translate("bs::Document", "Washout");
        break;
    }
    return segment;
}

Document::ScriptRef Document::script(int segment)
{
    if (segment < 0)
        return {m_project.viaPoints, m_project.timing, m_project.policy, m_project.virtualKnots};
    Script &s = m_project.segments[std::size_t(segment)].script;
    return {s.viaPoints, s.timing, s.policy, s.virtualKnots};
}

const std::vector<Row> &Document::viaPoints() const
{
    return m_activeSegment < 0 ? m_project.viaPoints
                               : m_project.segments[std::size_t(m_activeSegment)].script.viaPoints;
}

const std::vector<planner::ViaPointTiming> &Document::timings() const
{
    return m_activeSegment < 0 ? m_project.timing
                               : m_project.segments[std::size_t(m_activeSegment)].script.timing;
}

const planner::TimePolicy &Document::timePolicy() const
{
    return m_activeSegment < 0 ? m_project.policy
                               : m_project.segments[std::size_t(m_activeSegment)].script.policy;
}

planner::VirtualKnots Document::virtualKnots() const
{
    return m_activeSegment < 0
               ? m_project.virtualKnots
               : m_project.segments[std::size_t(m_activeSegment)].script.virtualKnots;
}

bool Document::rowsEditable() const
{
    return m_activeSegment >= 0 || m_project.segments.empty();
}

void Document::setActiveSegment(int index)
{
    if (index < -1 || index >= static_cast<int>(m_project.segments.size()) ||
        (index >= 0 && m_project.segments[std::size_t(index)].kind != SegmentKind::ViaPoints))
        return;
    focus(index);
}

void Document::focus(int segment)
{
    if (segment == m_activeSegment)
        return;
    // Another script in the table: its rows replace the others (not an edit of the project).
    emit aboutToBeReset();
    m_activeSegment = segment;
    emit viaPointsReset();
    emit timePolicyChanged();
    emit activeSegmentChanged(m_activeSegment);
}

void Document::insertSegment(int index, const Segment &segment)
{
    const int size = static_cast<int>(m_project.segments.size());
    index = std::clamp(index, 0, size);
    const QString text =
        QCoreApplication::translate("bs::Document", "Add the segment \"%1\"").arg(segment.name);
    if (size > 0 || m_project.viaPoints.empty()) {
        m_undoStack->push(new InsertSegmentCommand(this, toHistory(index, segment), text));
        return;
    }
    // The first segment of a project with a script: the script becomes segment 0, the new one
    // follows it. Its cue at via point 1 becomes the segment's cue (it fires at its start);
    // the other cues tied to via points go, since a session ties cues to segments or times.
    Segment first;
    first.name = QCoreApplication::translate("bs::Document", "Script");
    first.kind = SegmentKind::ViaPoints;
    first.script = {m_project.viaPoints, m_project.timing, m_project.policy,
                    m_project.virtualKnots};
    std::vector<SceneCue> before, after;
    QStringList removed;
    if (m_project.scene) {
        before = m_project.scene->cues;
        for (const SceneCue &cue : before) {
            if (cue.time)
                after.push_back(cue);
            else if (cue.viaPoint == 1 && !first.cue)
                first.cue = SegmentCue{cue.name, cue.node};
            else
                removed << cue.name;
        }
    }
    auto *step = new QUndoCommand(text);
    new ScriptToSegmentCommand(this, first, before, after, removed, step);
    new InsertSegmentCommand(this, toHistory(1, segment), text, step);
    m_undoStack->push(step);
}

void Document::removeSegment(int index)
{
    if (index < 0 || index >= static_cast<int>(m_project.segments.size()))
        return;
    const Segment &segment = m_project.segments[std::size_t(index)];
    m_undoStack->push(new RemoveSegmentCommand(
        this, toHistory(index, segment),
        QCoreApplication::translate("bs::Document", "Delete the segment \"%1\"")
            .arg(segment.name)));
}

void Document::moveSegment(int from, int to)
{
    const int size = static_cast<int>(m_project.segments.size());
    if (from < 0 || from >= size || to < 0 || to >= size || from == to)
        return;
    m_undoStack->push(new MoveSegmentCommand(
        this, from, to,
        QCoreApplication::translate("bs::Document", "Move the segment \"%1\"")
            .arg(m_project.segments[std::size_t(from)].name)));
}

void Document::setSegment(int index, const Segment &segment, EditKey key)
{
    if (index < 0 || index >= static_cast<int>(m_project.segments.size()))
        return;
    pushValueEdit(
        &Document::applySegment, toHistory(index, m_project.segments[std::size_t(index)]),
        toHistory(index, segment), key,
        QCoreApplication::translate("bs::Document", "Change the segment \"%1\"").arg(segment.name));
}

void Document::touch()
{
    ++m_generation;
    emit changed();
}

void Document::applyCell(int segment, int row, int column, double value)
{
    focus(segment);
    script(segment).viaPoints[row][column] = value;
    emit cellChanged(row, column);
    touch();
}

void Document::applyTiming(int segment, int row, const planner::ViaPointTiming &timing)
{
    focus(segment);
    const ScriptRef s = script(segment);
    if (s.timing.empty())
        s.timing.resize(s.viaPoints.size());
    s.timing[row] = timing;
    emit timingChanged(row, row);
    touch();
}

void Document::applyNoTiming(int segment)
{
    focus(segment);
    const ScriptRef s = script(segment);
    s.timing.clear();
    if (!s.viaPoints.empty())
        emit timingChanged(0, static_cast<int>(s.viaPoints.size()) - 1);
    touch();
}

void Document::applyInsert(int segment, int position, const std::vector<Row> &rows,
                           const std::vector<planner::ViaPointTiming> &timing)
{
    focus(segment);
    const ScriptRef s = script(segment);
    const int count = static_cast<int>(rows.size());
    emit rowsAboutToBeInserted(position, position + count - 1);
    // The timing moves with the rows: one per via point, or none at all.
    if (s.timing.empty() && !planner::allFree(timing))
        s.timing.resize(s.viaPoints.size());
    if (!s.timing.empty()) {
        const auto at = s.timing.begin() + position;
        if (timing.empty())
            s.timing.insert(at, rows.size(), planner::ViaPointTiming{});
        else
            s.timing.insert(at, timing.begin(), timing.end());
    }
    s.viaPoints.insert(s.viaPoints.begin() + position, rows.begin(), rows.end());
    emit rowsInserted();
    touch();
}

void Document::applyRemove(int segment, int position, int count)
{
    focus(segment);
    const ScriptRef s = script(segment);
    emit rowsAboutToBeRemoved(position, position + count - 1);
    s.viaPoints.erase(s.viaPoints.begin() + position, s.viaPoints.begin() + position + count);
    if (!s.timing.empty())
        s.timing.erase(s.timing.begin() + position, s.timing.begin() + position + count);
    emit rowsRemoved();
    touch();
}

void Document::applyMove(int segment, int first, int count, int delta)
{
    focus(segment);
    const ScriptRef s = script(segment);
    // The timing moves with the rows.
    auto move = [&](auto &rows) {
        if (rows.empty())
            return;
        if (delta < 0)
            std::rotate(rows.begin() + first - 1, rows.begin() + first,
                        rows.begin() + first + count);
        else
            std::rotate(rows.begin() + first, rows.begin() + first + count,
                        rows.begin() + first + count + 1);
    };
    emit rowsAboutToBeMoved(first, first + count - 1, delta < 0 ? first - 1 : first + count + 1);
    move(s.viaPoints);
    move(s.timing);
    emit rowsMoved();
    touch();
}

void Document::applyViaPoints(int segment, ViaPointSpace space, const std::vector<Row> &rows,
                              const std::vector<planner::ViaPointTiming> &timing)
{
    focus(segment);
    const ScriptRef s = script(segment);
    emit aboutToBeReset();
    m_project.space = space;
    s.viaPoints = rows;
    s.timing = timing;
    emit viaPointsReset();
    touch();
}

void Document::applyTimePolicy(const ScriptValue<planner::TimePolicy> &policy)
{
    focus(policy.segment);
    script(policy.segment).policy = policy.value;
    emit timePolicyChanged();
    touch();
}

void Document::applyVirtualKnots(const ScriptValue<planner::VirtualKnots> &knots)
{
    focus(knots.segment);
    script(knots.segment).virtualKnots = knots.value;
    emit timePolicyChanged();
    touch();
}

void Document::applyPlatform(const PlatformSpec &platform)
{
    m_project.platform = platform;
    emit platformChanged();
    touch();
}

void Document::applyBoundary(const planner::Boundary &boundary)
{
    m_project.boundary = boundary;
    emit boundaryChanged();
    touch();
}

Document::HistoryScene Document::toHistory(const std::optional<SceneLink> &scene) const
{
    HistoryScene kept{scene, scene && QDir::isRelativePath(scene->file)};
    if (kept.relative)
        kept.link->file = resolveScenePath(*scene, m_filePath);
    return kept;
}

void Document::applyScene(const HistoryScene &scene)
{
    m_project.scene = scene.link;
    if (scene.relative)
        m_project.scene->file = relativeScenePath(scene.link->file, m_filePath);
    emit sceneChanged();
    touch();
}

void Document::applyCues(const std::vector<SceneCue> &cues)
{
    // Cues are only dropped (their via point deleted) or brought back (undone), never renamed:
    // the names in one list and not in the other are the cues that went or came back. Said on
    // every do, redo and undo of the step.
    auto missingFrom = [](const std::vector<SceneCue> &from, const std::vector<SceneCue> &in) {
        QStringList names;
        for (const SceneCue &cue : in)
            names << cue.name;
        QStringList missing;
        for (const SceneCue &cue : from)
            if (!names.removeOne(cue.name))
                missing << cue.name;
        return missing;
    };
    const QStringList removed = missingFrom(m_project.scene->cues, cues);
    const QStringList restored = missingFrom(cues, m_project.scene->cues);
    m_project.scene->cues = cues;
    emit sceneChanged();
    touch();
    if (!removed.isEmpty())
        emit cuesRemoved(removed);
    if (!restored.isEmpty())
        emit cuesRestored(restored);
}

void Document::applyInsertSegment(const IndexedSegment &segment)
{
    const int index = segment.index;
    m_project.segments.insert(m_project.segments.begin() + index, fromHistory(segment));
    emit segmentsChanged();
    if (m_activeSegment >= index) {
        ++m_activeSegment; // the same script, at another index
        emit activeSegmentChanged(m_activeSegment);
    }
    touch();
}

void Document::applyRemoveSegment(int index)
{
    if (m_activeSegment == index)
        focus(-1);
    m_project.segments.erase(m_project.segments.begin() + index);
    emit segmentsChanged();
    if (m_activeSegment > index) {
        --m_activeSegment;
        emit activeSegmentChanged(m_activeSegment);
    }
    touch();
}

void Document::applyMoveSegment(int from, int to)
{
    Segment moved = std::move(m_project.segments[std::size_t(from)]);
    m_project.segments.erase(m_project.segments.begin() + from);
    m_project.segments.insert(m_project.segments.begin() + to, std::move(moved));
    emit segmentsChanged();
    const int active = m_activeSegment;
    if (active == from)
        m_activeSegment = to;
    else if (from < active && active <= to)
        --m_activeSegment;
    else if (to <= active && active < from)
        ++m_activeSegment;
    if (m_activeSegment != active)
        emit activeSegmentChanged(m_activeSegment);
    touch();
}

void Document::applySegment(const IndexedSegment &history)
{
    const Segment segment = fromHistory(history);
    const int index = history.index;
    Segment &target = m_project.segments[std::size_t(index)];
    const bool active = index == m_activeSegment;
    if (active && segment.kind != SegmentKind::ViaPoints)
        focus(-1); // no longer a script
    const bool scriptChanged =
        active && m_activeSegment == index && target.script != segment.script;
    if (scriptChanged)
        emit aboutToBeReset();
    target = segment;
    if (scriptChanged) {
        emit viaPointsReset();
        emit timePolicyChanged();
    }
    emit segmentChanged(index);
    touch();
}

Document::IndexedSegment Document::toHistory(int index, const Segment &segment) const
{
    IndexedSegment kept{index, segment};
    const QDir folder = QFileInfo(m_filePath).absoluteDir();
    auto absolute = [&](QString &file, bool &relative) {
        relative = !file.isEmpty() && QDir::isRelativePath(file);
        if (relative)
            file = QDir::cleanPath(folder.filePath(file));
    };
    absolute(kept.segment.generator.recordFile, kept.recordRelative);
    absolute(kept.segment.washout.recordingFile, kept.recordingRelative);
    return kept;
}

Segment Document::fromHistory(const IndexedSegment &segment) const
{
    Segment kept = segment.segment;
    if (segment.recordRelative)
        kept.generator.recordFile = relativeScenePath(kept.generator.recordFile, m_filePath);
    if (segment.recordingRelative)
        kept.washout.recordingFile = relativeScenePath(kept.washout.recordingFile, m_filePath);
    return kept;
}

void Document::applyScriptToSegment(const Segment &script, const std::vector<SceneCue> &cues,
                                    const QStringList &removed)
{
    emit aboutToBeReset();
    m_project.segments.insert(m_project.segments.begin(), script);
    m_project.viaPoints.clear();
    m_project.timing.clear();
    if (m_project.scene)
        m_project.scene->cues = cues;
    m_activeSegment = 0; // the table goes on showing the same rows
    emit viaPointsReset();
    emit timePolicyChanged();
    emit segmentsChanged();
    if (m_project.scene)
        emit sceneChanged();
    emit activeSegmentChanged(m_activeSegment);
    touch();
    if (!removed.isEmpty())
        emit cuesRemoved(removed);
}

void Document::applySegmentToScript(const std::vector<SceneCue> &cues, const QStringList &restored)
{
    emit aboutToBeReset();
    const Script &script = m_project.segments.front().script;
    m_project.viaPoints = script.viaPoints;
    m_project.timing = script.timing;
    m_project.segments.erase(m_project.segments.begin());
    if (m_project.scene)
        m_project.scene->cues = cues;
    m_activeSegment = -1;
    emit viaPointsReset();
    emit timePolicyChanged();
    emit segmentsChanged();
    if (m_project.scene)
        emit sceneChanged();
    emit activeSegmentChanged(m_activeSegment);
    touch();
    if (!restored.isEmpty())
        emit cuesRestored(restored);
}

} // namespace bs
