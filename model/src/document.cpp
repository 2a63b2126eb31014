#include "model/document.h"

#include "model/cell_value.h"
#include "model/commands.h"
#include "model/scene_link.h"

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
    if (!saveProject(project, path, error))
        return false;
    if (project.scene != m_project.scene) {
        // The same file under another name: not an edit, so no undo step and no new generation.
        m_project.scene = project.scene;
        emit sceneChanged();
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
    if (row < 0 || row >= static_cast<int>(m_project.viaPoints.size()) || column < 0 ||
        column >= planner::kCylinders || !cellRange(m_project.space, column).contains(value))
        return false;
    const double before = m_project.viaPoints[row][column];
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
    if (row < 0 || row >= static_cast<int>(m_project.timing.size()))
        return {};
    return m_project.timing[row];
}

bool Document::setTiming(int row, const planner::ViaPointTiming &timing)
{
    if (row < 0 || row >= static_cast<int>(m_project.viaPoints.size()) || !timingInRange(timing))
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
    if (rows.empty())
        return;
    position = std::clamp(position, 0, static_cast<int>(m_project.viaPoints.size()));
    const QString text =
        !description.isEmpty()
            ? description
            : (rows.size() == 1
                   ? QCoreApplication::translate("bs::Document", "Insert a via point")
                   : QCoreApplication::translate("bs::Document", "Insert %n via points", nullptr,
                                                 static_cast<int>(rows.size())));
    const int size = static_cast<int>(m_project.viaPoints.size());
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
        if (r >= 0 && r < static_cast<int>(m_project.viaPoints.size()))
            copies.push_back(m_project.viaPoints[r]);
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
    const int size = static_cast<int>(m_project.viaPoints.size());
    for (int r : rows)
        if (r >= 0 && r < size)
            sorted << r;
    std::sort(sorted.begin(), sorted.end());
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    if (sorted.isEmpty() || size - sorted.size() < 2)
        return false;
    std::vector<RowBlock> blocks;
    const bool timed = !m_project.timing.empty();
    for (int r : sorted) {
        if (blocks.empty() ||
            blocks.back().first + static_cast<int>(blocks.back().rows.size()) != r)
            blocks.push_back({r, {}, {}});
        blocks.back().rows.push_back(m_project.viaPoints[r]);
        if (timed)
            blocks.back().timing.push_back(m_project.timing[r]);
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
    const int size = static_cast<int>(m_project.viaPoints.size());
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
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) {
        if (error)
            *error = QCoreApplication::translate("bs::Document", "%1: cannot open the file: %2")
                         .arg(path, file.errorString());
        return false;
    }
    std::optional<ViaPointSpace> headerSpace;
    QString problem;
    const auto rows =
        parseRows(QString::fromUtf8(file.readAll()), m_project.space, &problem, &headerSpace);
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
    if (space == m_project.space && *rows == m_project.viaPoints)
        return true;
    // Cues keep their via point numbers; those beyond the new rows go.
    const int size = static_cast<int>(m_project.viaPoints.size());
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
    if (scene != m_project.scene) {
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
    pushValueEdit(&Document::applyTimePolicy, m_project.policy, policy, key, text);
}

void Document::setVirtualKnots(planner::VirtualKnots knots)
{
    pushValueEdit(
        &Document::applyVirtualKnots, m_project.virtualKnots, knots, EditKey::None,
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
    const int viaPoints = static_cast<int>(m_project.viaPoints.size());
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

void Document::touch()
{
    ++m_generation;
    emit changed();
}

void Document::applyCell(int row, int column, double value)
{
    m_project.viaPoints[row][column] = value;
    emit cellChanged(row, column);
    touch();
}

void Document::applyTiming(int row, const planner::ViaPointTiming &timing)
{
    if (m_project.timing.empty())
        m_project.timing.resize(m_project.viaPoints.size());
    m_project.timing[row] = timing;
    emit timingChanged(row, row);
    touch();
}

void Document::applyNoTiming()
{
    m_project.timing.clear();
    if (!m_project.viaPoints.empty())
        emit timingChanged(0, static_cast<int>(m_project.viaPoints.size()) - 1);
    touch();
}

void Document::applyInsert(int position, const std::vector<Row> &rows,
                           const std::vector<planner::ViaPointTiming> &timing)
{
    const int count = static_cast<int>(rows.size());
    emit rowsAboutToBeInserted(position, position + count - 1);
    // The timing moves with the rows: one per via point, or none at all.
    if (m_project.timing.empty() && !planner::allFree(timing))
        m_project.timing.resize(m_project.viaPoints.size());
    if (!m_project.timing.empty()) {
        const auto at = m_project.timing.begin() + position;
        if (timing.empty())
            m_project.timing.insert(at, rows.size(), planner::ViaPointTiming{});
        else
            m_project.timing.insert(at, timing.begin(), timing.end());
    }
    m_project.viaPoints.insert(m_project.viaPoints.begin() + position, rows.begin(), rows.end());
    emit rowsInserted();
    touch();
}

void Document::applyRemove(int position, int count)
{
    emit rowsAboutToBeRemoved(position, position + count - 1);
    m_project.viaPoints.erase(m_project.viaPoints.begin() + position,
                              m_project.viaPoints.begin() + position + count);
    if (!m_project.timing.empty())
        m_project.timing.erase(m_project.timing.begin() + position,
                               m_project.timing.begin() + position + count);
    emit rowsRemoved();
    touch();
}

void Document::applyMove(int first, int count, int delta)
{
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
    move(m_project.viaPoints);
    move(m_project.timing);
    emit rowsMoved();
    touch();
}

void Document::applyViaPoints(ViaPointSpace space, const std::vector<Row> &rows,
                              const std::vector<planner::ViaPointTiming> &timing)
{
    emit aboutToBeReset();
    m_project.space = space;
    m_project.viaPoints = rows;
    m_project.timing = timing;
    emit viaPointsReset();
    touch();
}

void Document::applyTimePolicy(const planner::TimePolicy &policy)
{
    m_project.policy = policy;
    emit timePolicyChanged();
    touch();
}

void Document::applyVirtualKnots(const planner::VirtualKnots &knots)
{
    m_project.virtualKnots = knots;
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

} // namespace bs
