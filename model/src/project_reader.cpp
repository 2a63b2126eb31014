// Reading project and preset files into values. Every error is one line naming the source, the
// field and the value: "<source>: <field>: <what is wrong>, got <value>" (docs/project-format.md).
#include "project_reader.h"

#include "json_keys.h"

#include "model/cell_value.h"

#include <QCoreApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonParseError>
#include <QRegularExpression>
#include <QtMath>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <limits>
#include <tuple>
#include <utility>

namespace bs::detail {

namespace {

constexpr const char *kPresetFormat = "balance-studio-preset";
constexpr int kPresetFormatVersion = 1;

// "Absurd" bounds (docs/project-format.md): far beyond any platform, small enough that the
// planner's arithmetic stays well inside double precision.
// kMaxCoordinateMm, kMaxAngleDeg and kMaxLengthMm (cell_value.h) bound the via points too.
constexpr double kMaxWeight = 1e6; //!< time and jerk weights

const char *const kPoseNames[planner::kCylinders] = {"x", "y", "z", "roll", "pitch", "yaw"};

//! What a number must satisfy; the message says which bound it breaks.
struct Rule
{
    enum Kind
    {
        Symmetric,   //!< -max <= v <= max
        Positive,    //!< 0 < v <= max
        NonNegative, //!< 0 <= v <= max
        HalfOpen,    //!< 0 <= v < max
    };
    Kind kind;
    double max;
    const char *unit; //!< a unit symbol, not translated ("" for none)
};

constexpr Rule kCoordinate{Rule::Symmetric, kMaxCoordinateMm, "mm"};
constexpr Rule kAngle{Rule::Symmetric, kMaxAngleDeg, "deg"};
constexpr Rule kDistance{Rule::Positive, kMaxCoordinateMm, "mm"};
constexpr Rule kLength{Rule::Positive, kMaxLengthMm, "mm"};
constexpr Rule kHalfSpacing{Rule::HalfOpen, 60.0, "deg"};
constexpr Rule kSpeedLimit{Rule::Positive, kMaxRate, "mm/s"};
constexpr Rule kAccelerationLimit{Rule::Positive, kMaxRate, "mm/s^2"};
constexpr Rule kBoundarySpeed{Rule::Symmetric, kMaxRate, "mm/s"};
constexpr Rule kBoundaryAcceleration{Rule::Symmetric, kMaxRate, "mm/s^2"};
constexpr Rule kTime{Rule::Positive, kMaxTotalTimeS, "s"};
constexpr Rule kWeight{Rule::NonNegative, kMaxWeight, ""};
constexpr Rule kPercent{Rule::Positive, 100.0, "%"};
constexpr Rule kTimePoint{Rule::NonNegative, kMaxTotalTimeS, "s"}; //!< a pin, a hold, a cue's time

// Sessions (issue 10): the ranges of planner/generators.h and washout.h, with absurd upper bounds.
constexpr qsizetype kMaxSegments = 10000;
constexpr qsizetype kMaxAxes = 64;              //!< axes of one sine or sum_of_sines
constexpr double kMaxComponents = 4096;         //!< sines of a sea state
constexpr double kMaxSeed = 9007199254740992.0; //!< 2^53: every whole number a JSON number holds
constexpr Rule kSampleHz{Rule::Positive, 1000.0, "Hz"};
constexpr Rule kFrequencyHz{Rule::Positive, 100.0, "Hz"};
constexpr Rule kFrequencyRad{Rule::Positive, 1000.0, "rad/s"};
constexpr Rule kReturnFrequency{Rule::NonNegative, 1000.0, "rad/s"};
constexpr Rule kFilterHz{Rule::Positive, 10000.0, "Hz"};
constexpr Rule kDamping{Rule::Positive, 100.0, ""};
constexpr Rule kScale{Rule::NonNegative, 100.0, ""};
constexpr Rule kFalloff{Rule::NonNegative, 10.0, ""};
constexpr Rule kSpread{Rule::NonNegative, 1.0, ""};
constexpr Rule kPerMinute{Rule::Positive, 6000.0, ""};
constexpr Rule kPhase{Rule::Symmetric, 360.0, "deg"};
constexpr Rule kWaveHeight{Rule::Positive, 100.0, "m"};
constexpr Rule kPeriod{Rule::Positive, 1000.0, "s"};
constexpr Rule kGamma{Rule::Positive, 100.0, ""};
constexpr Rule kHeaveScale{Rule::Symmetric, kMaxCoordinateMm, "mm/m"};
constexpr Rule kTimeScale{Rule::Positive, 1000.0, ""};
constexpr Rule kDecay{Rule::Positive, 1000.0, "1/s"};
constexpr Rule kTiltRate{Rule::Positive, 360.0, "deg/s"};
constexpr Rule kTiltLimit{Rule::Positive, 90.0, "deg"};

//! Text from the file, made safe for a one-line message: control characters become escapes.
QString oneLine(const QString &text)
{
    QString out;
    out.reserve(text.size());
    for (const QChar c : text) {
        if (c.unicode() < 0x20 || c.unicode() == 0x7f || c == QChar::LineSeparator ||
            c == QChar::ParagraphSeparator)
            out += QStringLiteral("\\u%1").arg(c.unicode(), 4, 16, QLatin1Char('0'));
        else
            out += c;
    }
    return out;
}

QString withUnit(double value, const char *unit)
{
    return *unit ? QStringLiteral("%1 %2").arg(formatNumber(value), QLatin1String(unit))
                 : formatNumber(value);
}

//! A JSON value as the user wrote it, shortened: for the "got ..." part of a message.
QString describe(const QJsonValue &value)
{
    constexpr qsizetype kMaxChars = 60;
    QString text;
    switch (value.type()) {
    case QJsonValue::Undefined:
        return QCoreApplication::translate("bs::Project", "nothing");
    case QJsonValue::Null:
        return QStringLiteral("null");
    case QJsonValue::Bool:
        return value.toBool() ? QStringLiteral("true") : QStringLiteral("false");
    case QJsonValue::Double:
        return formatNumber(value.toDouble());
    case QJsonValue::String:
        text = QLatin1Char('"') + oneLine(value.toString()) + QLatin1Char('"');
        break;
    case QJsonValue::Array:
        text = QString::fromUtf8(QJsonDocument(value.toArray()).toJson(QJsonDocument::Compact));
        break;
    case QJsonValue::Object:
        text = QString::fromUtf8(QJsonDocument(value.toObject()).toJson(QJsonDocument::Compact));
        break;
    }
    if (text.size() > kMaxChars)
        text = text.left(kMaxChars - 3) + QStringLiteral("...");
    return text;
}

QString join(std::initializer_list<const char *> names)
{
    QStringList list;
    for (const char *n : names)
        list << QLatin1String(n);
    return list.join(QStringLiteral(", "));
}

//! "1, 2": every version from 1 to `newest`.
QString supportedVersions(int newest)
{
    QStringList versions;
    for (int v = 1; v <= newest; ++v)
        versions << QString::number(v);
    return versions.join(QStringLiteral(", "));
}

QString cylinderField(const QString &field, int index)
{
    return QCoreApplication::translate("bs::Project", "%1, cylinder %2").arg(field).arg(index + 1);
}

QString viaPointField(int index)
{
    return QCoreApplication::translate("bs::Project", "via point %1").arg(index + 1);
}

//! Reads one JSON document into values, stopping at the first error. Every message is one line:
//! "<source>: <field>: <what is wrong>, got <value>".
class ProjectReader
{
public:
    explicit ProjectReader(QString source)
        : m_source(std::move(source))
    {}

    const QString &error() const { return m_error; }

    bool fail(const QString &field, const QString &what)
    {
        m_error =
            QCoreApplication::translate("bs::Project", "%1: %2: %3").arg(m_source, field, what);
        return false;
    }
    bool fail(const QString &field, const QString &what, const QString &got)
    {
        m_error = QCoreApplication::translate("bs::Project", "%1: %2: %3, got %4")
                      .arg(m_source, field, what, got);
        return false;
    }
    bool fail(const QString &field, const QString &what, const QJsonValue &got)
    {
        return fail(field, what, describe(got));
    }
    bool missing(const QString &field)
    {
        return fail(field, QCoreApplication::translate("bs::Project", "a required key is missing"));
    }

    //! Rejects keys outside `known`: in a nested object a typo must not silently drop a limit.
    bool onlyKnownKeys(const QJsonObject &object, const QString &path,
                       std::initializer_list<const char *> known)
    {
        for (auto it = object.begin(); it != object.end(); ++it) {
            bool found = false;
            for (const char *k : known)
                found = found || it.key() == QLatin1String(k);
            if (!found) {
                return fail(
                    path + QLatin1Char('.') + oneLine(it.key()),
                    QCoreApplication::translate("bs::Project", "unknown key; known keys here: %1")
                        .arg(join(known)));
            }
        }
        return true;
    }

    bool readObject(const QJsonValue &value, const QString &field, QJsonObject &out)
    {
        if (!value.isObject()) {
            return fail(field, QCoreApplication::translate("bs::Project", "must be an object"),
                        value);
        }
        out = value.toObject();
        return true;
    }

    bool readString(const QJsonValue &value, const QString &field, QString &out)
    {
        if (!value.isString()) {
            return fail(field, QCoreApplication::translate("bs::Project", "must be a string"),
                        value);
        }
        out = value.toString();
        return true;
    }

    bool readNumber(const QJsonValue &value, const QString &field, const Rule &rule, double &out)
    {
        if (!value.isDouble()) {
            return fail(field, QCoreApplication::translate("bs::Project", "must be a number"),
                        value);
        }
        const double v = value.toDouble();
        if (!std::isfinite(v)) {
            return fail(field,
                        QCoreApplication::translate("bs::Project", "must be a finite number"),
                        value);
        }
        switch (rule.kind) {
        case Rule::Symmetric:
            if (std::abs(v) > rule.max) {
                return fail(field,
                            QCoreApplication::translate("bs::Project", "must be within \u00b1%1")
                                .arg(withUnit(rule.max, rule.unit)),
                            value);
            }
            break;
        case Rule::Positive:
            if (v <= 0.0) {
                return fail(field, QCoreApplication::translate("bs::Project", "must be positive"),
                            value);
            }
            break;
        case Rule::NonNegative:
        case Rule::HalfOpen:
            if (v < 0.0) {
                return fail(field,
                            QCoreApplication::translate("bs::Project", "must not be negative"),
                            value);
            }
            break;
        }
        if (rule.kind == Rule::HalfOpen && v >= rule.max) {
            return fail(field,
                        QCoreApplication::translate("bs::Project", "must be below %1")
                            .arg(withUnit(rule.max, rule.unit)),
                        value);
        }
        if (rule.kind != Rule::Symmetric && v > rule.max) {
            return fail(field,
                        QCoreApplication::translate("bs::Project", "must be at most %1")
                            .arg(withUnit(rule.max, rule.unit)),
                        value);
        }
        out = v;
        return true;
    }

    //! A number for all six cylinders, or a list of six numbers (cylinder 1 first).
    bool readPerCylinder(const QJsonValue &value, const QString &field, const Rule &rule,
                         planner::CylinderValues &out)
    {
        if (value.isDouble()) {
            double v = 0.0;
            if (!readNumber(value, field, rule, v))
                return false;
            out = planner::uniform(v);
            return true;
        }
        const QJsonArray array = value.toArray();
        if (!value.isArray() || array.size() != planner::kCylinders) {
            return fail(field,
                        QCoreApplication::translate(
                            "bs::Project", "must be a number or a list of 6 numbers (one per "
                                           "cylinder)"),
                        value);
        }
        planner::CylinderValues values{};
        for (int j = 0; j < planner::kCylinders; ++j) {
            if (!readNumber(array[j], cylinderField(field, j), rule, values[j]))
                return false;
        }
        out = values;
        return true;
    }

    //! Six hinge points [x, y, z], cylinder 1 first.
    bool readJoints(const QJsonValue &value, const QString &field,
                    std::array<Eigen::Vector3d, planner::kCylinders> &out)
    {
        const QJsonArray rows = value.toArray();
        if (!value.isArray() || rows.size() != planner::kCylinders) {
            return fail(field,
                        QCoreApplication::translate("bs::Project",
                                                    "must be a list of 6 points [x, y, z] (one per "
                                                    "cylinder)"),
                        value);
        }
        for (int j = 0; j < planner::kCylinders; ++j) {
            const QString rowField = cylinderField(field, j);
            const QJsonArray row = rows[j].toArray();
            if (!rows[j].isArray() || row.size() != 3) {
                return fail(rowField,
                            QCoreApplication::translate("bs::Project",
                                                        "must be a list of 3 numbers [x, y, z]"),
                            rows[j]);
            }
            for (int k = 0; k < 3; ++k) {
                const QString elementField =
                    QStringLiteral("%1, %2").arg(rowField, QLatin1String(kPoseNames[k]));
                if (!readNumber(row[k], elementField, kCoordinate, out[j][k]))
                    return false;
            }
        }
        return true;
    }

    bool readStroke(const QJsonValue &value, const QString &field, planner::Limits &limits)
    {
        const QJsonArray pair = value.toArray();
        if (!value.isArray() || pair.size() != 2) {
            return fail(field,
                        QCoreApplication::translate("bs::Project",
                                                    "must be a list of 2 numbers [min, max]"),
                        value);
        }
        double low = 0.0;
        double high = 0.0;
        if (!readNumber(pair[0], field + QStringLiteral(", min"), kLength, low) ||
            !readNumber(pair[1], field + QStringLiteral(", max"), kLength, high))
            return false;
        if (low >= high) {
            return fail(
                field,
                QCoreApplication::translate("bs::Project", "the minimum must be below the maximum"),
                value);
        }
        limits.strokeMin = low;
        limits.strokeMax = high;
        return true;
    }

    //! A platform object. With a preset (`allowPreset`) every key overrides the preset's value;
    //! without one the geometry, home height, stroke and the velocity and acceleration limits are
    //! required.
    bool readPlatform(const QJsonValue &value, const QString &path, bool allowPreset,
                      PlatformSpec &out)
    {
        QJsonObject object;
        if (!value.isObject()) {
            return fail(path,
                        QCoreApplication::translate(
                            "bs::Project", "must be an object such as {\"preset\": \"g-balance\"}"),
                        value);
        }
        object = value.toObject();
        if (!onlyKnownKeys(object, path,
                           {"preset", "semi_regular", "base_joints_mm", "platform_joints_mm",
                            "home_height_mm", "stroke_mm", "velocity_limit_mm_s",
                            "acceleration_limit_mm_s2", "min_speed_mm_s", "limit_use_percent"}))
            return false;
        auto field = [&path](const char *key) {
            return path + QLatin1Char('.') + QLatin1String(key);
        };

        PlatformSpec spec;
        const bool fromPreset = object.contains(QLatin1String("preset"));
        if (fromPreset) {
            if (!allowPreset) {
                return fail(field("preset"),
                            QCoreApplication::translate("bs::Project",
                                                        "a preset cannot name another preset"),
                            object.value(QLatin1String("preset")));
            }
            QString name;
            if (!readString(object.value(QLatin1String("preset")), field("preset"), name))
                return false;
            const QStringList known = presetNames();
            if (!known.contains(name)) {
                return fail(
                    field("preset"),
                    QCoreApplication::translate("bs::Project", "unknown preset; known presets: %1")
                        .arg(known.join(QStringLiteral(", "))),
                    object.value(QLatin1String("preset")));
            }
            QString presetError;
            const auto preset = loadPreset(name, &presetError);
            if (!preset)
                return fail(field("preset"), presetError);
            spec = *preset;
        }

        const bool hasSemiRegular = object.contains(QLatin1String("semi_regular"));
        if (hasSemiRegular && (object.contains(QLatin1String("base_joints_mm")) ||
                               object.contains(QLatin1String("platform_joints_mm")))) {
            return fail(field("semi_regular"),
                        QCoreApplication::translate("bs::Project",
                                                    "give either semi_regular or base_joints_mm "
                                                    "and platform_joints_mm, not both"));
        }
        if (!fromPreset) {
            const char *required[] = {"home_height_mm", "stroke_mm", "velocity_limit_mm_s",
                                      "acceleration_limit_mm_s2"};
            if (!hasSemiRegular) {
                for (const char *key : {"base_joints_mm", "platform_joints_mm"}) {
                    if (!object.contains(QLatin1String(key)))
                        return missing(field(key));
                }
            }
            for (const char *key : required) {
                if (!object.contains(QLatin1String(key)))
                    return missing(field(key));
            }
        }

        auto has = [&object](const char *key) { return object.contains(QLatin1String(key)); };
        auto at = [&object](const char *key) { return object.value(QLatin1String(key)); };
        planner::Geometry &g = spec.geometry;
        if (has("home_height_mm") &&
            !readNumber(at("home_height_mm"), field("home_height_mm"), kDistance, g.homeHeight))
            return false;
        if (hasSemiRegular && !readSemiRegular(at("semi_regular"), field("semi_regular"), g))
            return false;
        if (has("base_joints_mm") &&
            !readJoints(at("base_joints_mm"), field("base_joints_mm"), g.baseJoints))
            return false;
        if (has("platform_joints_mm") &&
            !readJoints(at("platform_joints_mm"), field("platform_joints_mm"), g.platformJoints))
            return false;
        planner::Limits &limits = spec.limits;
        if (has("stroke_mm") && !readStroke(at("stroke_mm"), field("stroke_mm"), limits))
            return false;
        if (has("velocity_limit_mm_s") &&
            !readPerCylinder(at("velocity_limit_mm_s"), field("velocity_limit_mm_s"), kSpeedLimit,
                             limits.velocity))
            return false;
        if (has("acceleration_limit_mm_s2") &&
            !readPerCylinder(at("acceleration_limit_mm_s2"), field("acceleration_limit_mm_s2"),
                             kAccelerationLimit, limits.acceleration))
            return false;
        if (has("min_speed_mm_s") && !readPerCylinder(at("min_speed_mm_s"), field("min_speed_mm_s"),
                                                      kSpeedLimit, limits.minSpeed))
            return false;
        if (has("limit_use_percent") &&
            !readNumber(at("limit_use_percent"), field("limit_use_percent"), kPercent,
                        spec.limitUsePercent))
            return false;
        // A percentage below 1 is a fraction written where a percentage belongs (0.9 for 90 %):
        // planned as it stands it would crawl at under 1 % of the limits.
        if (has("limit_use_percent") && spec.limitUsePercent < 1.0)
            return fail(field("limit_use_percent"),
                        QCoreApplication::translate("bs::Project",
                                                    "is a percentage from 1 to 100 (write 90 for "
                                                    "90 %), got %1")
                            .arg(spec.limitUsePercent));

        const std::string problem = g.validate();
        if (!problem.empty())
            return fail(path, QString::fromStdString(problem));
        out = spec;
        return true;
    }

    bool readSemiRegular(const QJsonValue &value, const QString &path, planner::Geometry &geometry)
    {
        QJsonObject object;
        if (!readObject(value, path, object))
            return false;
        if (!onlyKnownKeys(object, path,
                           {"base_radius_mm", "platform_radius_mm", "base_half_spacing_deg",
                            "platform_half_spacing_deg"}))
            return false;
        double base = 0.0, platform = 0.0, baseSpacing = 0.0, platformSpacing = 0.0;
        const std::pair<const char *, std::pair<const Rule *, double *>> keys[] = {
            {"base_radius_mm", {&kDistance, &base}},
            {"platform_radius_mm", {&kDistance, &platform}},
            {"base_half_spacing_deg", {&kHalfSpacing, &baseSpacing}},
            {"platform_half_spacing_deg", {&kHalfSpacing, &platformSpacing}},
        };
        for (const auto &[key, target] : keys) {
            const QString field = path + QLatin1Char('.') + QLatin1String(key);
            if (!object.contains(QLatin1String(key)))
                return missing(field);
            if (!readNumber(object.value(QLatin1String(key)), field, *target.first, *target.second))
                return false;
        }
        const double home = geometry.homeHeight;
        geometry =
            planner::Geometry::semiRegular(base, platform, home, baseSpacing, platformSpacing);
        return true;
    }

    //! The format and version keys, checked before anything else so that a newer file gets the
    //! version message rather than one about a key this build does not know.
    bool readHeader(const QJsonObject &root, const char *format, int version)
    {
        const QString formatKey = QStringLiteral("format");
        if (!root.contains(formatKey))
            return missing(formatKey);
        if (root.value(formatKey) != QJsonValue(QLatin1String(format))) {
            return fail(formatKey,
                        QCoreApplication::translate("bs::Project", "must be \"%1\"")
                            .arg(QLatin1String(format)),
                        root.value(formatKey));
        }
        const QString versionKey = QStringLiteral("version");
        if (!root.contains(versionKey))
            return missing(versionKey);
        const QJsonValue v = root.value(versionKey);
        const double d = v.toDouble(-1.0);
        if (!v.isDouble() || d != std::floor(d)) {
            return fail(versionKey,
                        QCoreApplication::translate("bs::Project", "must be a whole number"), v);
        }
        if (d > version) {
            return fail(versionKey,
                        QCoreApplication::translate(
                            "bs::Project",
                            "the file is from a newer Balance Studio; supported versions: %1")
                            .arg(supportedVersions(version)),
                        v);
        }
        if (d < 1) {
            return fail(versionKey,
                        QCoreApplication::translate("bs::Project",
                                                    "unsupported version; supported versions: %1")
                            .arg(supportedVersions(version)),
                        v);
        }
        return true;
    }

    //! `inSegment`: the rows of a segment, whose messages name the list before the via point.
    bool readViaPoints(const QJsonValue &value, const QString &field, ViaPointSpace space,
                       std::vector<Row> &out, bool inSegment = false)
    {
        if (!value.isArray()) {
            return fail(field, QCoreApplication::translate("bs::Project", "must be a list of rows"),
                        value);
        }
        const QJsonArray rows = value.toArray();
        if (rows.size() < 2) {
            return fail(
                field,
                QCoreApplication::translate("bs::Project", "at least 2 via points are needed"),
                QString::number(rows.size()));
        }
        const bool workspace = space == ViaPointSpace::Workspace;
        std::vector<Row> result;
        result.reserve(std::size_t(rows.size()));
        for (qsizetype i = 0; i < rows.size(); ++i) {
            const QString rowField =
                inSegment ? QStringLiteral("%1, %2").arg(field, viaPointField(int(i)))
                          : viaPointField(int(i));
            const QJsonArray row = rows[i].toArray();
            if (!rows[i].isArray() || row.size() != planner::kCylinders) {
                return fail(
                    rowField,
                    workspace
                        ? QCoreApplication::translate(
                              "bs::Project", "must be a list of 6 numbers [x, y, z, roll, pitch, "
                                             "yaw]")
                        : QCoreApplication::translate(
                              "bs::Project", "must be a list of 6 cylinder lengths [L1, ..., L6]"),
                    rows[i]);
            }
            Row r{};
            for (int k = 0; k < planner::kCylinders; ++k) {
                const QString elementField =
                    workspace ? QStringLiteral("%1, %2").arg(rowField, QLatin1String(kPoseNames[k]))
                              : cylinderField(rowField, k);
                const Rule &rule = workspace ? (k < 3 ? kCoordinate : kAngle) : kLength;
                if (!readNumber(row[k], elementField, rule, r[k]))
                    return false;
            }
            result.push_back(r);
        }
        out = std::move(result);
        return true;
    }

    bool readBoundary(const QJsonValue &value, planner::Boundary &out)
    {
        const QString path = QStringLiteral("boundary");
        QJsonObject object;
        if (!readObject(value, path, object))
            return false;
        if (!onlyKnownKeys(object, path,
                           {"start_velocity_mm_s", "end_velocity_mm_s", "start_acceleration_mm_s2",
                            "end_acceleration_mm_s2"}))
            return false;
        const std::pair<const char *, std::pair<const Rule *, planner::CylinderValues *>> keys[] = {
            {"start_velocity_mm_s", {&kBoundarySpeed, &out.startVelocity}},
            {"end_velocity_mm_s", {&kBoundarySpeed, &out.endVelocity}},
            {"start_acceleration_mm_s2", {&kBoundaryAcceleration, &out.startAcceleration}},
            {"end_acceleration_mm_s2", {&kBoundaryAcceleration, &out.endAcceleration}},
        };
        for (const auto &[key, target] : keys) {
            if (object.contains(QLatin1String(key)) &&
                !readPerCylinder(object.value(QLatin1String(key)),
                                 path + QLatin1Char('.') + QLatin1String(key), *target.first,
                                 *target.second))
                return false;
        }
        return true;
    }

    bool readTimePolicy(const QJsonValue &value, const QString &path, planner::TimePolicy &out)
    {
        QJsonObject object;
        if (!readObject(value, path, object))
            return false;
        if (!onlyKnownKeys(object, path, {"kind", "total_time_s", "time_weight", "jerk_weight"}))
            return false;
        auto field = [&path](const char *key) {
            return path + QLatin1Char('.') + QLatin1String(key);
        };

        planner::TimePolicy policy;
        QString kind;
        if (!object.contains(QLatin1String("kind")))
            return missing(field("kind"));
        if (!readString(object.value(QLatin1String("kind")), field("kind"), kind))
            return false;
        if (!planner::policyFromString(kind.toStdString(), policy.kind)) {
            return fail(field("kind"),
                        QCoreApplication::translate("bs::Project", "unknown kind; known kinds: %1")
                            .arg(join({"fixed", "weighted", "min_speed", "equal"})),
                        object.value(QLatin1String("kind")));
        }
        const bool needsTime =
            policy.kind == planner::PolicyKind::Fixed || policy.kind == planner::PolicyKind::Equal;
        if (needsTime && !object.contains(QLatin1String("total_time_s")))
            return missing(field("total_time_s"));
        // Keys the kind does not use are still read (and kept), so that switching the kind in
        // the editor and back loses nothing.
        if (object.contains(QLatin1String("total_time_s")) &&
            !readNumber(object.value(QLatin1String("total_time_s")), field("total_time_s"), kTime,
                        policy.totalTime))
            return false;
        if (object.contains(QLatin1String("time_weight")) &&
            !readNumber(object.value(QLatin1String("time_weight")), field("time_weight"), kWeight,
                        policy.timeWeight))
            return false;
        if (object.contains(QLatin1String("jerk_weight")) &&
            !readNumber(object.value(QLatin1String("jerk_weight")), field("jerk_weight"), kWeight,
                        policy.jerkWeight))
            return false;
        if (policy.kind == planner::PolicyKind::Weighted && policy.timeWeight == 0.0 &&
            policy.jerkWeight == 0.0) {
            return fail(path,
                        QCoreApplication::translate(
                            "bs::Project", "time_weight and jerk_weight cannot both be zero"),
                        QStringLiteral("time_weight %1, jerk_weight %2")
                            .arg(formatNumber(policy.timeWeight), formatNumber(policy.jerkWeight)));
        }
        out = policy;
        return true;
    }

    //! A non-empty string without control characters (a file name, a node name, a cue name).
    bool readName(const QJsonValue &value, const QString &field, QString &out)
    {
        if (!readString(value, field, out))
            return false;
        if (out.trimmed().isEmpty()) {
            return fail(field, QCoreApplication::translate("bs::Project", "must not be empty"),
                        value);
        }
        if (oneLine(out) != out) {
            return fail(
                field,
                QCoreApplication::translate("bs::Project", "must not contain control characters"),
                value);
        }
        return true;
    }

    //! The "scene" object; `viaPoints` bounds the cues' via points. In a session (`session`)
    //! a cue tied to a via point is refused: its cues belong to segments or to times.
    bool readScene(const QJsonValue &value, std::size_t viaPoints, bool session, SceneLink &out)
    {
        const QString path = QStringLiteral("scene");
        QJsonObject object;
        if (!readObject(value, path, object))
            return false;
        if (!onlyKnownKeys(object, path, {"file", "platform_node", "sha256", "cues"}))
            return false;
        auto field = [&path](const char *key) {
            return path + QLatin1Char('.') + QLatin1String(key);
        };
        SceneLink link;
        for (const auto &[key, target] : {std::pair<const char *, QString *>{"file", &link.file},
                                          {"platform_node", &link.platformNode}}) {
            if (!object.contains(QLatin1String(key)))
                return missing(field(key));
            if (!readName(object.value(QLatin1String(key)), field(key), *target))
                return false;
        }
        if (object.contains(QLatin1String("sha256"))) {
            const QJsonValue hash = object.value(QLatin1String("sha256"));
            static const QRegularExpression hex(QStringLiteral("^[0-9a-f]{64}$"));
            if (!hash.isString() || !hex.match(hash.toString()).hasMatch()) {
                return fail(field("sha256"),
                            QCoreApplication::translate("bs::Project",
                                                        "must be 64 lower-case hexadecimal digits"),
                            hash);
            }
            link.sha256 = hash.toString();
        }
        if (object.contains(QLatin1String("cues"))) {
            const QJsonValue cuesValue = object.value(QLatin1String("cues"));
            if (!cuesValue.isArray()) {
                return fail(field("cues"),
                            QCoreApplication::translate("bs::Project", "must be a list of cues"),
                            cuesValue);
            }
            const QJsonArray cues = cuesValue.toArray();
            for (qsizetype i = 0; i < cues.size(); ++i) {
                const QString cuePath = QCoreApplication::translate("bs::Project", "%1, cue %2")
                                            .arg(field("cues"))
                                            .arg(i + 1);
                QJsonObject cueObject;
                if (!readObject(cues[i], cuePath, cueObject))
                    return false;
                if (!onlyKnownKeys(cueObject, cuePath, {"name", "via_point", "time_s", "node"}))
                    return false;
                auto cueField = [&cuePath](const char *key) {
                    return QStringLiteral("%1, %2").arg(cuePath, QLatin1String(key));
                };
                SceneCue cue;
                if (!cueObject.contains(QLatin1String("name")))
                    return missing(cueField("name"));
                if (!readName(cueObject.value(QLatin1String("name")), cueField("name"), cue.name))
                    return false;
                const bool hasVia = cueObject.contains(QLatin1String("via_point"));
                const bool hasTime = cueObject.contains(QLatin1String("time_s"));
                if (hasVia == hasTime) {
                    return fail(cuePath, QCoreApplication::translate(
                                             "bs::Project",
                                             "a cue needs exactly one of via_point and time_s"));
                }
                if (hasVia && session) {
                    return fail(cueField("via_point"),
                                QCoreApplication::translate(
                                    "bs::Project",
                                    "a session cannot tie a cue to a via point: give the segment "
                                    "a \"cue\" (it fires at the segment's start) or give the cue "
                                    "a time_s"),
                                cueObject.value(QLatin1String("via_point")));
                }
                if (hasVia) {
                    if (!readViaPointNumber(cueObject.value(QLatin1String("via_point")),
                                            cueField("via_point"), viaPoints, cue.viaPoint))
                        return false;
                } else {
                    double t = 0.0;
                    if (!readNumber(cueObject.value(QLatin1String("time_s")), cueField("time_s"),
                                    kTimePoint, t))
                        return false;
                    cue.viaPoint = 0;
                    cue.time = t;
                }
                if (cueObject.contains(QLatin1String("node")) &&
                    !readName(cueObject.value(QLatin1String("node")), cueField("node"), cue.node))
                    return false;
                link.cues.push_back(cue);
            }
        }
        out = link;
        return true;
    }

    //! A via point as the user counts, 1 to `viaPoints`.
    bool readViaPointNumber(const QJsonValue &value, const QString &field, std::size_t viaPoints,
                            int &out)
    {
        const double v = value.toDouble(-1.0);
        if (!value.isDouble() || v != std::floor(v) || v < 1.0 || v > double(viaPoints)) {
            return fail(
                field,
                QCoreApplication::translate("bs::Project", "must be a via point from 1 to %1")
                    .arg(viaPoints),
                value);
        }
        out = int(v);
        return true;
    }

    //! "via_point_timing": entries naming a via point (each at most once) and what it says about
    //! time; `out` gets one entry per via point (free where the file names none).
    bool readTiming(const QJsonValue &value, const QString &path, std::size_t viaPoints,
                    std::vector<planner::ViaPointTiming> &out)
    {
        if (!value.isArray()) {
            return fail(path,
                        QCoreApplication::translate("bs::Project",
                                                    "must be a list such as [{\"via_point\": 3, "
                                                    "\"arrival_s\": 4.0}]"),
                        value);
        }
        const QJsonArray entries = value.toArray();
        std::vector<planner::ViaPointTiming> timing(entries.isEmpty() ? 0 : viaPoints);
        std::vector<int> entryOf(viaPoints, 0); // the entry (from 1) that named each via point
        for (qsizetype i = 0; i < entries.size(); ++i) {
            const QString entryPath = QStringLiteral("%1[%2]").arg(path).arg(i + 1);
            auto field = [&entryPath](const char *key) {
                return entryPath + QLatin1Char('.') + QLatin1String(key);
            };
            QJsonObject entry;
            if (!readObject(entries[i], entryPath, entry))
                return false;
            if (!onlyKnownKeys(
                    entry, entryPath,
                    {"via_point", "arrival_s", "hold_s", "min_interval_s", "max_interval_s"}))
                return false;
            if (!entry.contains(QLatin1String("via_point")))
                return missing(field("via_point"));
            int via = 0;
            if (!readViaPointNumber(entry.value(QLatin1String("via_point")), field("via_point"),
                                    viaPoints, via))
                return false;
            if (const int earlier = entryOf[std::size_t(via - 1)]; earlier > 0) {
                return fail(field("via_point"),
                            QCoreApplication::translate("bs::Project",
                                                        "via point %1 is timed already by %2[%3]")
                                .arg(via)
                                .arg(path)
                                .arg(earlier),
                            entry.value(QLatin1String("via_point")));
            }
            entryOf[std::size_t(via - 1)] = int(i + 1);
            planner::ViaPointTiming &t = timing[std::size_t(via - 1)];
            const std::tuple<const char *, const Rule *, double *> keys[] = {
                {"arrival_s", &kTimePoint, &t.arrival},
                {"hold_s", &kTimePoint, &t.hold},
                {"min_interval_s", &kTimePoint, &t.minInterval},
                {"max_interval_s", &kTime, &t.maxInterval}};
            for (const auto &[key, rule, target] : keys) {
                if (entry.contains(QLatin1String(key)) &&
                    !readNumber(entry.value(QLatin1String(key)), field(key), *rule, *target))
                    return false;
            }
        }
        // Entries that say nothing (only "via_point") mean no timing, as no entry does.
        if (planner::allFree(timing))
            timing.clear();
        out = std::move(timing);
        return true;
    }

    bool readVirtualKnots(const QJsonValue &value, const QString &field, planner::VirtualKnots &out)
    {
        QString text;
        if (!readString(value, field, text))
            return false;
        for (auto knots : {planner::VirtualKnots::Midpoint, planner::VirtualKnots::Optimized}) {
            if (text == QLatin1String(planner::toString(knots))) {
                out = knots;
                return true;
            }
        }
        return fail(field,
                    QCoreApplication::translate("bs::Project", "must be \"midpoint\" or "
                                                               "\"optimized\""),
                    value);
    }

    // --- Sessions (issue 10, docs/project-format.md "Sessions") -------------------------------

    bool readBool(const QJsonValue &value, const QString &field, bool &out)
    {
        if (!value.isBool()) {
            return fail(field, QCoreApplication::translate("bs::Project", "must be true or false"),
                        value);
        }
        out = value.toBool();
        return true;
    }

    //! A whole number from `low` to `high`.
    bool readWhole(const QJsonValue &value, const QString &field, double low, double high,
                   double &out)
    {
        const double v = value.toDouble(std::numeric_limits<double>::quiet_NaN());
        if (!value.isDouble() || v != std::floor(v) || v < low || v > high) {
            return fail(
                field,
                QCoreApplication::translate("bs::Project", "must be a whole number from %1 to %2")
                    .arg(formatNumber(low), formatNumber(high)),
                value);
        }
        out = v;
        return true;
    }

    bool readSeed(const QJsonValue &value, const QString &field, std::uint64_t &out)
    {
        double v = 0.0;
        if (!readWhole(value, field, 0.0, kMaxSeed, v))
            return false;
        out = std::uint64_t(v);
        return true;
    }

    //! One of `names` (the file's words), its index in `index`.
    bool readChoice(const QJsonValue &value, const QString &field,
                    std::initializer_list<const char *> names, const QString &unknown, int &index)
    {
        QString text;
        if (!readString(value, field, text))
            return false;
        int i = 0;
        for (const char *name : names) {
            if (text == QLatin1String(name)) {
                index = i;
                return true;
            }
            ++i;
        }
        return fail(field, unknown.arg(join(names)), value);
    }

    //! "x" .. "yaw"; `horizontal` allows only x and y (an earthquake's axis).
    bool readAxis(const QJsonValue &value, const QString &field, bool horizontal,
                  planner::PoseAxis &out)
    {
        const QString unknown =
            QCoreApplication::translate("bs::Project", "unknown axis; known axes: %1");
        int index = 0;
        const bool ok =
            horizontal
                ? readChoice(value, field, {"x", "y"}, unknown, index)
                : readChoice(value, field, {"x", "y", "z", "roll", "pitch", "yaw"}, unknown, index);
        if (ok)
            out = static_cast<planner::PoseAxis>(index);
        return ok;
    }

    //! An amplitude or height on `axis`: mm for x, y, z; degrees in the file, radians here
    //! for roll, pitch, yaw.
    bool readOnAxis(const QJsonValue &value, const QString &field, planner::PoseAxis axis,
                    Rule::Kind kind, double &out)
    {
        const bool rotational = axis >= planner::PoseAxis::Roll;
        const Rule rule{kind, rotational ? kMaxAngleDeg : kMaxCoordinateMm,
                        rotational ? "deg" : "mm"};
        if (!readNumber(value, field, rule, out))
            return false;
        if (rotational)
            out = radiansFromFile(out);
        return true;
    }

    //! A number in degrees in the file, radians in `out`.
    bool readDegrees(const QJsonValue &value, const QString &field, const Rule &rule, double &out)
    {
        if (!readNumber(value, field, rule, out))
            return false;
        out = radiansFromFile(out);
        return true;
    }

    //! A list of at most kMaxAxes objects, each read by `readOne(object, path)`.
    template <typename ReadOne>
    bool readAxisList(const QJsonValue &value, const QString &field, ReadOne readOne)
    {
        const QJsonArray list = value.toArray();
        if (!value.isArray() || list.isEmpty() || list.size() > kMaxAxes) {
            return fail(field,
                        QCoreApplication::translate(
                            "bs::Project",
                            "must be a list of 1 to %1 axes such as [{\"axis\": \"roll\", "
                            "\"amplitude\": 2}]")
                            .arg(kMaxAxes),
                        value);
        }
        for (qsizetype i = 0; i < list.size(); ++i) {
            const QString path =
                QCoreApplication::translate("bs::Project", "%1, axis %2").arg(field).arg(i + 1);
            QJsonObject object;
            if (!readObject(list[i], path, object) || !readOne(object, path))
                return false;
        }
        return true;
    }

    //! Reads the keys of `object` that it has, each with its own reader; "<path>.<key>" or
    //! "<path>, <key>" names them (`separator`).
    struct Key
    {
        const char *name;
        std::function<bool(const QJsonValue &, const QString &)> read;
    };
    bool readKeys(const QJsonObject &object, const QString &path, QChar separator,
                  const std::vector<Key> &keys)
    {
        for (const Key &key : keys) {
            const QString field = separator == QLatin1Char(',')
                                      ? QStringLiteral("%1, %2").arg(path, QLatin1String(key.name))
                                      : path + separator + QLatin1String(key.name);
            if (object.contains(QLatin1String(key.name)) &&
                !key.read(object.value(QLatin1String(key.name)), field))
                return false;
        }
        return true;
    }
    //! The names of `keys`, for onlyKnownKeys.
    bool onlyKeys(const QJsonObject &object, const QString &path, QChar separator,
                  const std::vector<Key> &keys)
    {
        for (auto it = object.begin(); it != object.end(); ++it) {
            bool found = std::any_of(keys.begin(), keys.end(), [&](const Key &k) {
                return it.key() == QLatin1String(k.name);
            });
            if (!found) {
                QStringList known;
                for (const Key &k : keys)
                    known << QLatin1String(k.name);
                return fail(
                    separator == QLatin1Char(',')
                        ? QStringLiteral("%1, %2").arg(path, oneLine(it.key()))
                        : path + separator + oneLine(it.key()),
                    QCoreApplication::translate("bs::Project", "unknown key; known keys here: %1")
                        .arg(known.join(QStringLiteral(", "))));
            }
        }
        return true;
    }

    Key number(const char *name, const Rule &rule, double &out)
    {
        return {name, [this, &rule, &out](const QJsonValue &v, const QString &f) {
                    return readNumber(v, f, rule, out);
                }};
    }
    Key degrees(const char *name, const Rule &rule, double &out)
    {
        return {name, [this, &rule, &out](const QJsonValue &v, const QString &f) {
                    return readDegrees(v, f, rule, out);
                }};
    }
    Key seed(std::uint64_t &out)
    {
        return {"seed", [this, &out](const QJsonValue &v, const QString &f) {
                    return readSeed(v, f, out);
                }};
    }

    //! "duration_s" and "ramp_s" of a generator (the ramp at most half the duration).
    bool checkRamp(const QJsonObject &object, const QString &path,
                   const planner::GeneratorTiming &timing)
    {
        if (timing.ramp > timing.duration / 2.0) {
            return fail(path + QStringLiteral(".ramp_s"),
                        QCoreApplication::translate("bs::Project",
                                                    "must be at most half of duration_s (%1 s)")
                            .arg(formatNumber(timing.duration / 2.0)),
                        object.contains(QLatin1String("ramp_s"))
                            ? object.value(QLatin1String("ramp_s"))
                            : QJsonValue(timing.ramp));
        }
        return true;
    }

    //! A filter of the washout: {"order", "natural_frequency_rad_s", "damping", "scale"}.
    bool readFilter(const QJsonValue &value, const QString &path, planner::WashoutFilter &out)
    {
        QJsonObject object;
        if (!readObject(value, path, object))
            return false;
        double order = out.order;
        const std::vector<Key> keys = {
            {"order",
             [&](const QJsonValue &v, const QString &f) { return readWhole(v, f, 1, 2, order); }},
            number("natural_frequency_rad_s", kFrequencyRad, out.naturalFrequency),
            number("damping", kDamping, out.damping),
            number("scale", kScale, out.scale),
        };
        if (!onlyKeys(object, path, QLatin1Char('.'), keys) ||
            !readKeys(object, path, QLatin1Char('.'), keys))
            return false;
        out.order = int(order);
        return true;
    }

    bool readWashout(const QJsonValue &value, const QString &path, WashoutSpec &out)
    {
        QJsonObject object;
        if (!readObject(value, path, object))
            return false;
        planner::WashoutParams &p = out.params;
        const std::vector<Key> keys = {
            {"recording", [&](const QJsonValue &v,
                              const QString &f) { return readName(v, f, out.recordingFile); }},
            {"translation", [&](const QJsonValue &v,
                                const QString &f) { return readFilter(v, f, p.translation); }},
            number("return_frequency_rad_s", kReturnFrequency, p.returnFrequency),
            {"tilt",
             [&](const QJsonValue &v, const QString &f) { return readFilter(v, f, p.tilt); }},
            degrees("tilt_rate_limit_deg_s", kTiltRate, p.tiltRateLimit),
            degrees("tilt_limit_deg", kTiltLimit, p.tiltLimit),
            {"rotation",
             [&](const QJsonValue &v, const QString &f) { return readFilter(v, f, p.rotation); }},
            number("filter_hz", kFilterHz, p.filterHz),
        };
        // No "recording" (none chosen yet) is read as "": planning the session says so.
        return onlyKeys(object, path, QLatin1Char('.'), keys) &&
               readKeys(object, path, QLatin1Char('.'), keys);
    }

    bool readGenerator(const QJsonValue &value, const QString &path, GeneratorSpec &out)
    {
        QJsonObject object;
        if (!readObject(value, path, object))
            return false;
        const QString typeField = path + QStringLiteral(".type");
        if (object.contains(QLatin1String("type"))) {
            QString type;
            if (!readString(object.value(QLatin1String("type")), typeField, type))
                return false;
            if (!generatorKindFromString(type, out.kind)) {
                return fail(
                    typeField,
                    QCoreApplication::translate("bs::Project", "unknown type; known types: %1")
                        .arg(join({"sine", "sum_of_sines", "bumps", "waves", "earthquake"})),
                    object.value(QLatin1String("type")));
            }
        }
        auto field = [&path](const char *key) {
            return path + QLatin1Char('.') + QLatin1String(key);
        };
        planner::GeneratorTiming timing;
        std::vector<Key> keys = {{"type", [](const QJsonValue &, const QString &) { return true; }},
                                 number("duration_s", kTime, timing.duration),
                                 number("ramp_s", kTimePoint, timing.ramp)};
        switch (out.kind) {
        case GeneratorKind::Sine: {
            planner::SineParams &p = out.sine;
            timing = p.timing;
            keys.push_back(
                {"axes", [&](const QJsonValue &v, const QString &f) {
                     p.components.clear();
                     return readAxisList(v, f, [&](const QJsonObject &o, const QString &axisPath) {
                         planner::SineComponent c;
                         double phase = 0.0;
                         const std::vector<Key> axisKeys = {
                             {"axis",
                              [&](const QJsonValue &a, const QString &af) {
                                  return readAxis(a, af, false, c.axis);
                              }},
                             {"amplitude",
                              [&](const QJsonValue &a, const QString &af) {
                                  return readOnAxis(a, af, c.axis, Rule::NonNegative, c.amplitude);
                              }},
                             number("frequency_hz", kFrequencyHz, c.frequencyHz),
                             degrees("phase_deg", kPhase, phase),
                         };
                         if (!onlyKeys(o, axisPath, QLatin1Char(','), axisKeys))
                             return false;
                         if (!o.contains(QLatin1String("axis")))
                             return missing(axisPath + QStringLiteral(", axis"));
                         if (!readKeys(o, axisPath, QLatin1Char(','), axisKeys))
                             return false;
                         c.phase = phase;
                         p.components.push_back(c);
                         return true;
                     });
                 }});
            break;
        }
        case GeneratorKind::SumOfSines: {
            planner::SumOfSinesParams &p = out.sumOfSines;
            timing = p.timing;
            keys.push_back(
                {"axes", [&](const QJsonValue &v, const QString &f) {
                     p.axes.clear();
                     return readAxisList(v, f, [&](const QJsonObject &o, const QString &axisPath) {
                         planner::SumOfSinesAxis a;
                         const std::vector<Key> axisKeys = {
                             {"axis",
                              [&](const QJsonValue &x, const QString &xf) {
                                  return readAxis(x, xf, false, a.axis);
                              }},
                             {"amplitude",
                              [&](const QJsonValue &x, const QString &xf) {
                                  return readOnAxis(x, xf, a.axis, Rule::NonNegative, a.amplitude);
                              }},
                         };
                         if (!onlyKeys(o, axisPath, QLatin1Char(','), axisKeys))
                             return false;
                         if (!o.contains(QLatin1String("axis")))
                             return missing(axisPath + QStringLiteral(", axis"));
                         if (!readKeys(o, axisPath, QLatin1Char(','), axisKeys))
                             return false;
                         p.axes.push_back(a);
                         return true;
                     });
                 }});
            keys.push_back(number("base_frequency_hz", kFrequencyHz, p.baseFrequencyHz));
            keys.push_back(number("max_frequency_hz", kFrequencyHz, p.maxFrequencyHz));
            keys.push_back(number("falloff", kFalloff, p.falloff));
            keys.push_back(seed(p.seed));
            break;
        }
        case GeneratorKind::Bumps: {
            planner::BumpsParams &p = out.bumps;
            timing = p.timing;
            // The axis first: the height's unit is the axis's.
            if (object.contains(QLatin1String("axis")) &&
                !readAxis(object.value(QLatin1String("axis")), field("axis"), false, p.axis))
                return false;
            keys.push_back({"axis", [](const QJsonValue &, const QString &) { return true; }});
            keys.push_back({"height", [&](const QJsonValue &v, const QString &f) {
                                return readOnAxis(v, f, p.axis, Rule::Symmetric, p.height);
                            }});
            keys.push_back(number("height_spread", kSpread, p.heightSpread));
            keys.push_back(number("per_minute", kPerMinute, p.perMinute));
            keys.push_back(number("bump_duration_s", kTime, p.bumpDuration));
            keys.push_back(seed(p.seed));
            break;
        }
        case GeneratorKind::Waves: {
            planner::WavesParams &p = out.waves;
            timing = p.timing;
            keys.push_back(
                {"spectrum", [&](const QJsonValue &v, const QString &f) {
                     int index = 0;
                     if (!readChoice(v, f, {"jonswap", "pierson_moskowitz"},
                                     QCoreApplication::translate(
                                         "bs::Project", "unknown spectrum; known spectra: %1"),
                                     index))
                         return false;
                     p.spectrum = index == 0 ? planner::WavesParams::Spectrum::Jonswap
                                             : planner::WavesParams::Spectrum::PiersonMoskowitz;
                     return true;
                 }});
            keys.push_back(number("significant_height_m", kWaveHeight, p.significantHeight));
            keys.push_back(number("peak_period_s", kPeriod, p.peakPeriod));
            keys.push_back({"gamma", [&](const QJsonValue &v, const QString &f) {
                                if (!readNumber(v, f, kGamma, p.gamma))
                                    return false;
                                if (p.gamma < 1.0) {
                                    return fail(f,
                                                QCoreApplication::translate("bs::Project",
                                                                            "must be at least 1"),
                                                v);
                                }
                                return true;
                            }});
            keys.push_back(degrees("heading_deg", kPhase, p.heading));
            keys.push_back(number("heave_mm_per_m", kHeaveScale, p.heaveScale));
            keys.push_back(number("tilt_scale", kScale, p.tiltScale));
            keys.push_back({"components", [&](const QJsonValue &v, const QString &f) {
                                double n = 0.0;
                                if (!readWhole(v, f, 4, kMaxComponents, n))
                                    return false;
                                p.components = int(n);
                                return true;
                            }});
            keys.push_back(seed(p.seed));
            break;
        }
        case GeneratorKind::Earthquake: {
            planner::EarthquakeParams &p = out.earthquake;
            timing = p.timing;
            keys.push_back(
                {"source", [&](const QJsonValue &v, const QString &f) {
                     int index = 0;
                     if (!readChoice(v, f, {"record", "synthetic"},
                                     QCoreApplication::translate(
                                         "bs::Project", "unknown source; known sources: %1"),
                                     index))
                         return false;
                     p.source = index == 0 ? planner::EarthquakeParams::Source::Record
                                           : planner::EarthquakeParams::Source::Synthetic;
                     return true;
                 }});
            keys.push_back({"record", [&](const QJsonValue &v, const QString &f) {
                                return readName(v, f, out.recordFile);
                            }});
            keys.push_back({"record_unit", [&](const QJsonValue &v, const QString &f) {
                                int index = 0;
                                if (!readChoice(v, f, {"g", "m/s^2"},
                                                QCoreApplication::translate(
                                                    "bs::Project", "unknown unit; known units: %1"),
                                                index))
                                    return false;
                                out.recordInG = index == 0;
                                return true;
                            }});
            keys.push_back({"axis", [&](const QJsonValue &v, const QString &f) {
                                return readAxis(v, f, true, p.axis);
                            }});
            keys.push_back(number("peak_displacement_mm", kDistance, p.peakDisplacement));
            keys.push_back(number("time_scale", kTimeScale, p.timeScale));
            keys.push_back(number("ground_frequency_hz", kFrequencyHz, p.groundFrequencyHz));
            keys.push_back(number("ground_damping", kDamping, p.groundDamping));
            keys.push_back(number("build_up_s", kTimePoint, p.buildUp));
            keys.push_back(number("strong_motion_s", kTime, p.strongMotion));
            keys.push_back(number("decay_per_s", kDecay, p.decay));
            keys.push_back(seed(p.seed));
            break;
        }
        }
        if (!onlyKeys(object, path, QLatin1Char('.'), keys) ||
            !readKeys(object, path, QLatin1Char('.'), keys) || !checkRamp(object, path, timing))
            return false;
        switch (out.kind) {
        case GeneratorKind::Sine:
            out.sine.timing = timing;
            if (out.sine.components.empty())
                return missing(field("axes"));
            break;
        case GeneratorKind::SumOfSines:
            out.sumOfSines.timing = timing;
            if (out.sumOfSines.axes.empty())
                return missing(field("axes"));
            if (out.sumOfSines.maxFrequencyHz < 2.0 * out.sumOfSines.baseFrequencyHz) {
                return fail(field("max_frequency_hz"),
                            QCoreApplication::translate(
                                "bs::Project",
                                "must be at least twice base_frequency_hz (%1 Hz), so that there "
                                "is at least one component")
                                .arg(formatNumber(2.0 * out.sumOfSines.baseFrequencyHz)),
                            QJsonValue(out.sumOfSines.maxFrequencyHz));
            }
            break;
        case GeneratorKind::Bumps:
            out.bumps.timing = timing;
            break;
        case GeneratorKind::Waves:
            out.waves.timing = timing;
            break;
        case GeneratorKind::Earthquake:
            out.earthquake.timing = timing; // no "record" (none chosen yet): planning says so
            break;
        }
        return true;
    }

    //! The "centre" of a generator or washout: a workspace row [x, y, z, roll, pitch, yaw].
    bool readCentre(const QJsonValue &value, const QString &field, Row &out)
    {
        const QJsonArray row = value.toArray();
        if (!value.isArray() || row.size() != planner::kCylinders) {
            return fail(field,
                        QCoreApplication::translate(
                            "bs::Project", "must be a list of 6 numbers [x, y, z, roll, pitch, "
                                           "yaw]"),
                        value);
        }
        for (int k = 0; k < planner::kCylinders; ++k) {
            if (!readNumber(row[k],
                            QStringLiteral("%1, %2").arg(field, QLatin1String(kPoseNames[k])),
                            k < 3 ? kCoordinate : kAngle, out[std::size_t(k)]))
                return false;
        }
        return true;
    }

    //! One segment; `space` is the session's (its via_points segments all use its key).
    bool readSegment(const QJsonValue &value, int index, ViaPointSpace space, Segment &out)
    {
        QString path =
            QCoreApplication::translate("bs::Project", "segments, segment %1").arg(index + 1);
        QJsonObject object;
        if (!readObject(value, path, object))
            return false;
        Segment segment;
        if (object.contains(QLatin1String("name"))) {
            if (!readString(object.value(QLatin1String("name")), path + QStringLiteral(", name"),
                            segment.name))
                return false;
            if (oneLine(segment.name) != segment.name) {
                return fail(path + QStringLiteral(", name"),
                            QCoreApplication::translate("bs::Project",
                                                        "must not contain control characters"),
                            object.value(QLatin1String("name")));
            }
            if (!segment.name.isEmpty())
                path = QCoreApplication::translate("bs::Project", "segments, segment %1 (\"%2\")")
                           .arg(index + 1)
                           .arg(segment.name);
        }
        auto field = [&path](const char *key) {
            return QStringLiteral("%1, %2").arg(path, QLatin1String(key));
        };
        if (!object.contains(QLatin1String("kind")))
            return missing(field("kind"));
        QString kind;
        if (!readString(object.value(QLatin1String("kind")), field("kind"), kind))
            return false;
        if (!segmentKindFromString(kind, segment.kind)) {
            return fail(field("kind"),
                        QCoreApplication::translate("bs::Project", "unknown kind; known kinds: %1")
                            .arg(join({"via_points", "hold", "generator", "washout"})),
                        object.value(QLatin1String("kind")));
        }

        std::vector<Key> keys = {
            {"name", [](const QJsonValue &, const QString &) { return true; }},
            {"kind", [](const QJsonValue &, const QString &) { return true; }},
            {"cue",
             [&](const QJsonValue &v, const QString &f) {
                 QJsonObject cue;
                 if (!readObject(v, f, cue) || !onlyKnownKeys(cue, f, {"name", "node"}))
                     return false;
                 SegmentCue c;
                 if (!cue.contains(QLatin1String("name")))
                     return missing(f + QStringLiteral(".name"));
                 if (!readName(cue.value(QLatin1String("name")), f + QStringLiteral(".name"),
                               c.name))
                     return false;
                 if (cue.contains(QLatin1String("node")) &&
                     !readName(cue.value(QLatin1String("node")), f + QStringLiteral(".node"),
                               c.node))
                     return false;
                 segment.cue = c;
                 return true;
             }},
            {"transition_s",
             [&](const QJsonValue &v, const QString &f) {
                 double t = 0.0;
                 if (!readNumber(v, f, kTime, t))
                     return false;
                 segment.transition = t;
                 return true;
             }},
        };
        const char *rowsKey =
            space == ViaPointSpace::Workspace ? "via_points" : "joint_via_points_mm";
        switch (segment.kind) {
        case SegmentKind::ViaPoints: {
            const char *otherKey =
                space == ViaPointSpace::Workspace ? "joint_via_points_mm" : "via_points";
            if (object.contains(QLatin1String(otherKey))) {
                return fail(field(otherKey),
                            QCoreApplication::translate("bs::Project",
                                                        "a session has one kind of via points: "
                                                        "give %1, as its other segments do")
                                .arg(QLatin1String(rowsKey)));
            }
            if (!object.contains(QLatin1String(rowsKey)))
                return missing(field(rowsKey));
            if (!object.contains(QLatin1String("time_policy")))
                return missing(field("time_policy"));
            Script &script = segment.script;
            // The rows first: the timing names them.
            if (!readViaPoints(object.value(QLatin1String(rowsKey)), field(rowsKey), space,
                               script.viaPoints, true))
                return false;
            keys.push_back({rowsKey, [](const QJsonValue &, const QString &) { return true; }});
            keys.push_back({"via_point_timing", [&](const QJsonValue &v, const QString &f) {
                                return readTiming(v, f, script.viaPoints.size(), script.timing);
                            }});
            keys.push_back({"time_policy", [&](const QJsonValue &v, const QString &f) {
                                return readTimePolicy(v, f, script.policy);
                            }});
            keys.push_back({"virtual_knots", [&](const QJsonValue &v, const QString &f) {
                                return readVirtualKnots(v, f, script.virtualKnots);
                            }});
            break;
        }
        case SegmentKind::Hold:
            keys.push_back(number("duration_s", kTime, segment.holdDuration));
            break;
        case SegmentKind::Generator:
        case SegmentKind::Washout: {
            keys.push_back(number("sample_hz", kSampleHz, segment.sampleHz));
            keys.push_back({"fit_to_limits", [&](const QJsonValue &v, const QString &f) {
                                return readBool(v, f, segment.fitToLimits);
                            }});
            keys.push_back({"centre", [&](const QJsonValue &v, const QString &f) {
                                return readCentre(v, f, segment.centre);
                            }});
            const bool generator = segment.kind == SegmentKind::Generator;
            const char *key = generator ? "generator" : "washout";
            if (!object.contains(QLatin1String(key)))
                return missing(field(key));
            if (generator)
                keys.push_back({key, [&](const QJsonValue &v, const QString &f) {
                                    return readGenerator(v, f, segment.generator);
                                }});
            else
                keys.push_back({key, [&](const QJsonValue &v, const QString &f) {
                                    return readWashout(v, f, segment.washout);
                                }});
            break;
        }
        }
        if (!onlyKeys(object, path, QLatin1Char(','), keys) ||
            !readKeys(object, path, QLatin1Char(','), keys))
            return false;
        out = std::move(segment);
        return true;
    }

    bool readSegments(const QJsonValue &value, ViaPointSpace space, std::vector<Segment> &out)
    {
        const QString path = QStringLiteral("segments");
        const QJsonArray list = value.toArray();
        if (!value.isArray()) {
            return fail(path,
                        QCoreApplication::translate("bs::Project",
                                                    "must be a list such as [{\"name\": \"Rest\", "
                                                    "\"kind\": \"hold\", \"duration_s\": 5}]"),
                        value);
        }
        if (list.size() > kMaxSegments) {
            return fail(
                path,
                QCoreApplication::translate("bs::Project", "at most %1 segments").arg(kMaxSegments),
                QString::number(list.size()));
        }
        std::vector<Segment> segments(std::size_t(list.size()));
        for (qsizetype i = 0; i < list.size(); ++i) {
            if (!readSegment(list[i], int(i), space, segments[std::size_t(i)]))
                return false;
        }
        out = std::move(segments);
        return true;
    }

    //! The whole document; a JSON syntax error names the line, column and byte offset.
    bool readDocument(const QByteArray &json, QJsonObject &root)
    {
        QJsonParseError parseError;
        const QJsonDocument doc = QJsonDocument::fromJson(json, &parseError);
        if (parseError.error != QJsonParseError::NoError) {
            const qsizetype offset =
                qBound(qsizetype(0), qsizetype(parseError.offset), json.size());
            const QByteArray before = json.left(offset);
            const qsizetype lineStart = before.lastIndexOf('\n') + 1;
            const int line = int(before.count('\n')) + 1;
            const int column = int(QString::fromUtf8(before.mid(lineStart)).size()) + 1;
            return fail(QCoreApplication::translate("bs::Project", "line %1, column %2 (offset %3)")
                            .arg(line)
                            .arg(column)
                            .arg(offset),
                        QCoreApplication::translate("bs::Project", "not valid JSON: %1")
                            .arg(parseError.errorString()));
        }
        if (!doc.isObject()) {
            return fail(QCoreApplication::translate("bs::Project", "top level"),
                        QCoreApplication::translate("bs::Project", "must be a JSON object"),
                        doc.isArray() ? describe(doc.array()) : QStringLiteral("null"));
        }
        // Qt keeps the last of two equal keys; the file would say two things.
        if (const QString twice = duplicateJsonKey(json); !twice.isEmpty())
            return fail(twice,
                        QCoreApplication::translate("bs::Project", "is given more than once"));
        root = doc.object();
        return true;
    }

private:
    QString m_source;
    QString m_error;
};

} // namespace

QString formatNumber(double value)
{
    if (std::isnan(value))
        return QStringLiteral("nan");
    if (std::isinf(value))
        return value > 0 ? QStringLiteral("inf") : QStringLiteral("-inf");
    // Plain digits where they read well (100000, not 1e+05), the shortest exact form in any case.
    const double magnitude = std::abs(value);
    const bool plain = magnitude == 0.0 || (magnitude >= 1e-4 && magnitude < 1e15);
    return QString::number(value, plain ? 'f' : 'g', QLocale::FloatingPointShortest);
}

double radiansFromFile(double degrees)
{
    return qDegreesToRadians(degrees); // as the window converts what it shows
}

double degreesForFile(double radians)
{
    // The shortest decimal that reads back as exactly these radians ("2", not
    // "2.0000000000000004"), so that load -> save -> load keeps every value.
    const double degrees = qRadiansToDegrees(radians);
    for (int digits = 1; digits <= 17; ++digits) {
        const double d = QString::number(degrees, 'g', digits).toDouble();
        if (radiansFromFile(d) == radians)
            return d;
    }
    double up = degrees, down = degrees;
    for (int step = 0; step < 8; ++step) {
        up = std::nextafter(up, std::numeric_limits<double>::infinity());
        down = std::nextafter(down, -std::numeric_limits<double>::infinity());
        if (radiansFromFile(up) == radians)
            return up;
        if (radiansFromFile(down) == radians)
            return down;
    }
    return degrees;
}

std::optional<Project> readProject(const QByteArray &json, const QString &source, QString *error)
{
    ProjectReader reader(source);
    auto failed = [&]() -> std::optional<Project> {
        if (error)
            *error = reader.error();
        return std::nullopt;
    };

    QJsonObject root;
    if (!reader.readDocument(json, root) ||
        !reader.readHeader(root, kProjectFormat, kProjectFormatVersion))
        return failed();

    Project project;
    const QString nameKey = QStringLiteral("name");
    if (root.contains(nameKey) && !reader.readString(root.value(nameKey), nameKey, project.name))
        return failed();

    const QString platformKey = QStringLiteral("platform");
    if (!root.contains(platformKey)) {
        reader.missing(platformKey);
        return failed();
    }
    if (!reader.readPlatform(root.value(platformKey), platformKey, true, project.platform))
        return failed();

    // A session (issue 10): the via points belong to its via_points segments; the top level
    // only says which kind they are, with an empty list.
    const QString segmentsKey = QStringLiteral("segments");
    const bool session = root.contains(segmentsKey);
    const QString workspaceKey = QStringLiteral("via_points");
    const QString jointKey = QStringLiteral("joint_via_points_mm");
    const bool workspace = root.contains(workspaceKey);
    const bool joint = root.contains(jointKey);
    if (workspace && joint) {
        reader.fail(jointKey, QCoreApplication::translate(
                                  "bs::Project", "give either via_points or joint_via_points_mm, "
                                                 "not both"));
        return failed();
    }
    if (!workspace && !joint && !session) {
        reader.fail(workspaceKey,
                    QCoreApplication::translate(
                        "bs::Project", "a required key is missing (or give joint_via_points_mm)"));
        return failed();
    }
    project.space = joint ? ViaPointSpace::Joint : ViaPointSpace::Workspace;
    const QString rowsKey = joint ? jointKey : workspaceKey;
    const QString timingKey = QStringLiteral("via_point_timing");
    if (session) {
        if (!workspace && !joint) {
            // The kind of via points of the first via_points segment that names one.
            const QJsonArray segments = root.value(segmentsKey).toArray();
            for (const QJsonValue &segment : segments) {
                if (segment.toObject().contains(jointKey)) {
                    project.space = ViaPointSpace::Joint;
                    break;
                }
                if (segment.toObject().contains(workspaceKey))
                    break;
            }
        } else if (!root.value(rowsKey).isArray() || !root.value(rowsKey).toArray().isEmpty()) {
            reader.fail(rowsKey,
                        QCoreApplication::translate("bs::Project",
                                                    "in a session the via points belong to its "
                                                    "via_points segments: give an empty list []"),
                        root.value(rowsKey));
            return failed();
        }
        if (root.contains(timingKey)) {
            reader.fail(timingKey, QCoreApplication::translate(
                                       "bs::Project", "in a session the timing belongs to its "
                                                      "via_points segments"));
            return failed();
        }
        if (!reader.readSegments(root.value(segmentsKey), project.space, project.segments))
            return failed();
    } else {
        if (!reader.readViaPoints(root.value(rowsKey), rowsKey, project.space, project.viaPoints))
            return failed();
        if (root.contains(timingKey) &&
            !reader.readTiming(root.value(timingKey), timingKey, project.viaPoints.size(),
                               project.timing))
            return failed();
    }

    const QString boundaryKey = QStringLiteral("boundary");
    if (root.contains(boundaryKey) &&
        !reader.readBoundary(root.value(boundaryKey), project.boundary))
        return failed();

    // In a session the top-level policy's weights time the transitions: weighted by default.
    const QString policyKey = QStringLiteral("time_policy");
    if (session)
        project.policy.kind = planner::PolicyKind::Weighted;
    if (!root.contains(policyKey) && !session) {
        reader.missing(policyKey);
        return failed();
    }
    if (root.contains(policyKey) &&
        !reader.readTimePolicy(root.value(policyKey), policyKey, project.policy))
        return failed();

    const QString knotsKey = QStringLiteral("virtual_knots");
    if (root.contains(knotsKey) &&
        !reader.readVirtualKnots(root.value(knotsKey), knotsKey, project.virtualKnots))
        return failed();

    const QString sceneKey = QStringLiteral("scene");
    if (root.contains(sceneKey)) {
        SceneLink link;
        if (!reader.readScene(root.value(sceneKey), project.viaPoints.size(), session, link))
            return failed();
        project.scene = link;
    }

    // Unknown top-level keys are kept, not rejected: a later version's key survives a save.
    const QStringList known = {QStringLiteral("format"),
                               QStringLiteral("version"),
                               nameKey,
                               platformKey,
                               workspaceKey,
                               jointKey,
                               timingKey,
                               boundaryKey,
                               policyKey,
                               knotsKey,
                               sceneKey,
                               segmentsKey};
    for (auto it = root.begin(); it != root.end(); ++it) {
        if (!known.contains(it.key()))
            project.extra.insert(it.key(), it.value());
    }
    return project;
}

std::optional<PlatformSpec> readPreset(const QByteArray &json, const QString &source,
                                       QString *error)
{
    ProjectReader reader(source);
    QJsonObject root;
    PlatformSpec spec;
    const bool ok =
        reader.readDocument(json, root) &&
        reader.readHeader(root, kPresetFormat, kPresetFormatVersion) &&
        reader.onlyKnownKeys(root, QStringLiteral("preset"),
                             {"format", "version", "description", "notes", "platform"}) &&
        (root.contains(QLatin1String("platform"))
             ? reader.readPlatform(root.value(QLatin1String("platform")),
                                   QStringLiteral("platform"), false, spec)
             : reader.missing(QStringLiteral("platform")));
    if (!ok) {
        if (error)
            *error = reader.error();
        return std::nullopt;
    }
    return spec;
}

} // namespace bs::detail
