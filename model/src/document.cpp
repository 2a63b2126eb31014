#include "model/document.h"

#include "model/commands.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QUndoStack>

#include <algorithm>
#include <cmath>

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

} // namespace

bool sameTimePolicy(const planner::TimePolicy &a, const planner::TimePolicy &b)
{
    return a.kind == b.kind && a.totalTime == b.totalTime && a.timeWeight == b.timeWeight &&
           a.jerkWeight == b.jerkWeight;
}

bool sameBoundary(const planner::Boundary &a, const planner::Boundary &b)
{
    return a.startVelocity == b.startVelocity && a.endVelocity == b.endVelocity &&
           a.startAcceleration == b.startAcceleration && a.endAcceleration == b.endAcceleration;
}

bool samePlatform(const PlatformSpec &a, const PlatformSpec &b)
{
    const planner::Limits &la = a.limits;
    const planner::Limits &lb = b.limits;
    return a.preset == b.preset && a.geometry.baseJoints == b.geometry.baseJoints &&
           a.geometry.platformJoints == b.geometry.platformJoints &&
           a.geometry.homeHeight == b.geometry.homeHeight && la.strokeMin == lb.strokeMin &&
           la.strokeMax == lb.strokeMax && la.velocity == lb.velocity &&
           la.acceleration == lb.acceleration && la.minSpeed == lb.minSpeed;
}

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
    if (!saveProject(m_project, path, error))
        return false;
    if (m_filePath != path) {
        m_filePath = path;
        emit filePathChanged(m_filePath);
    }
    m_undoStack->setClean();
    return true;
}

std::optional<std::vector<Row>> Document::parseRows(const QString &text, QString *error,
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
    const bool decimalComma = separator != QLatin1Char(',');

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
            QString field = fields[c];
            if (decimalComma)
                field.replace(QLatin1Char(','), QLatin1Char('.'));
            bool ok = false;
            const double v = field.toDouble(&ok);
            if (!ok || !std::isfinite(v)) {
                bad = c;
                break;
            }
            values.push_back(v);
        }
        if (bad >= 0 && first) {
            first = false;
            if (headerSpace)
                *headerSpace = spaceOfHeader(fields);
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
        column >= planner::kCylinders || !std::isfinite(value))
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
    m_undoStack->push(new InsertRowsCommand(this, position, rows, text));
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
    std::vector<std::pair<int, std::vector<Row>>> blocks;
    for (int r : sorted) {
        if (!blocks.empty() &&
            blocks.back().first + static_cast<int>(blocks.back().second.size()) == r)
            blocks.back().second.push_back(m_project.viaPoints[r]);
        else
            blocks.push_back({r, {m_project.viaPoints[r]}});
    }
    m_undoStack->push(new RemoveRowsCommand(
        this, std::move(blocks),
        (sorted.size() == 1
             ? QCoreApplication::translate("bs::Document", "Delete a via point")
             : QCoreApplication::translate("bs::Document", "Delete %n via points", nullptr,
                                           static_cast<int>(sorted.size())))));
    return true;
}

bool Document::moveRows(int first, int count, int delta)
{
    const int size = static_cast<int>(m_project.viaPoints.size());
    if ((delta != -1 && delta != 1) || count < 1 || first < 0 || first + count > size ||
        first + delta < 0 || first + count + delta > size)
        return false;
    m_undoStack->push(new MoveRowsCommand(
        this, first, count, delta,
        delta < 0
            ? (count == 1 ? QCoreApplication::translate("bs::Document", "Move a via point up")
                          : QCoreApplication::translate("bs::Document", "Move %n via points up",
                                                        nullptr, count))
            : (count == 1 ? QCoreApplication::translate("bs::Document", "Move a via point down")
                          : QCoreApplication::translate("bs::Document", "Move %n via points down",
                                                        nullptr, count))));
    return true;
}

bool Document::pasteRows(int position, const QString &text, QString *error)
{
    const auto rows = parseRows(text, error);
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
    const auto rows = parseRows(QString::fromUtf8(file.readAll()), &problem, &headerSpace);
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
    m_undoStack->push(new ReplaceViaPointsCommand(
        this, space, *rows,
        QCoreApplication::translate("bs::Document", "Import %1").arg(QFileInfo(path).fileName())));
    return true;
}

void Document::setTimePolicy(const planner::TimePolicy &policy, EditKey key)
{
    if (sameTimePolicy(policy, m_project.policy))
        return;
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
    m_undoStack->push(new SetTimePolicyCommand(this, m_project.policy, policy, key, text));
}

void Document::setVirtualKnots(planner::VirtualKnots knots)
{
    if (knots == m_project.virtualKnots)
        return;
    m_undoStack->push(new SetVirtualKnotsCommand(
        this, m_project.virtualKnots, knots,
        knots == planner::VirtualKnots::Optimized
            ? QCoreApplication::translate("bs::Document", "Optimise the virtual knots")
            : QCoreApplication::translate("bs::Document", "Virtual knots at the midpoints")));
}

void Document::setPlatform(const PlatformSpec &platform, EditKey key)
{
    if (samePlatform(platform, m_project.platform))
        return;
    m_undoStack->push(new SetPlatformCommand(
        this, m_project.platform, platform, key,
        key == EditKey::MinSpeed
            ? QCoreApplication::translate("bs::Document", "Change the minimum speed")
            : QCoreApplication::translate("bs::Document", "Change the platform")));
}

void Document::setBoundary(const planner::Boundary &boundary)
{
    if (sameBoundary(boundary, m_project.boundary))
        return;
    m_undoStack->push(new SetBoundaryCommand(
        this, m_project.boundary, boundary,
        QCoreApplication::translate("bs::Document", "Change the start and end conditions")));
}

void Document::setScene(const std::optional<SceneLink> &scene)
{
    if (scene == m_project.scene)
        return;
    const QString text =
        !scene ? QCoreApplication::translate("bs::Document", "Remove the VR scene link")
        : !m_project.scene
            ? QCoreApplication::translate("bs::Document", "Link the VR scene")
            : QCoreApplication::translate("bs::Document", "Change the VR scene link");
    m_undoStack->push(new SetSceneCommand(this, m_project.scene, scene, text));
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

void Document::applyInsert(int position, const std::vector<Row> &rows)
{
    const int count = static_cast<int>(rows.size());
    emit rowsAboutToBeInserted(position, position + count - 1);
    m_project.viaPoints.insert(m_project.viaPoints.begin() + position, rows.begin(), rows.end());
    emit rowsInserted();
    touch();
}

void Document::applyRemove(int position, int count)
{
    emit rowsAboutToBeRemoved(position, position + count - 1);
    m_project.viaPoints.erase(m_project.viaPoints.begin() + position,
                              m_project.viaPoints.begin() + position + count);
    emit rowsRemoved();
    touch();
}

void Document::applyMove(int first, int count, int delta)
{
    auto &rows = m_project.viaPoints;
    if (delta < 0) {
        emit rowsAboutToBeMoved(first, first + count - 1, first - 1);
        std::rotate(rows.begin() + first - 1, rows.begin() + first, rows.begin() + first + count);
    } else {
        emit rowsAboutToBeMoved(first, first + count - 1, first + count + 1);
        std::rotate(rows.begin() + first, rows.begin() + first + count,
                    rows.begin() + first + count + 1);
    }
    emit rowsMoved();
    touch();
}

void Document::applyViaPoints(ViaPointSpace space, const std::vector<Row> &rows)
{
    emit aboutToBeReset();
    m_project.space = space;
    m_project.viaPoints = rows;
    emit viaPointsReset();
    touch();
}

void Document::applyTimePolicy(const planner::TimePolicy &policy)
{
    m_project.policy = policy;
    emit timePolicyChanged();
    touch();
}

void Document::applyVirtualKnots(planner::VirtualKnots knots)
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

void Document::applyScene(const std::optional<SceneLink> &scene)
{
    m_project.scene = scene;
    emit sceneChanged();
    touch();
}

} // namespace bs
