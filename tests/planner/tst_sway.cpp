// The sway measures against answers computed here, independently of the code under test: closed
// forms (a circle's chords, the Butterworth magnitude, the F quantile for two numerator degrees of
// freedom, the Hann window's spectrum of a tone on a bin), a printed table value, and seeded
// Gaussian data whose true covariance is known. Every tolerance says where it comes from.
#include "planner/sway.h"

#include <QTest>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

using namespace bs::planner;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kFs = 25.0; // the default resampling rate

#define NEAR(actual, expected, tolerance)                                                          \
    do {                                                                                           \
        const double a_ = (actual), e_ = (expected), t_ = (tolerance);                             \
        QVERIFY2(std::abs(a_ - e_) <= t_,                                                          \
                 qPrintable(QStringLiteral("%1 = %2, expected %3 within %4")                       \
                                .arg(#actual)                                                      \
                                .arg(a_, 0, 'g', 12)                                               \
                                .arg(e_, 0, 'g', 12)                                               \
                                .arg(t_, 0, 'g', 3)));                                             \
    } while (false)

//! n points at times k / hz, p(t) each.
SwayPath sampled(double hz, std::size_t n, const std::function<Eigen::Vector3d(double)> &p)
{
    SwayPath path;
    for (std::size_t k = 0; k < n; ++k) {
        const double t = double(k) / hz;
        path.time.push_back(t);
        path.points.push_back(p(t));
    }
    return path;
}

//! Zero-phase Butterworth gain of a forward-backward run: |H|^2 of the bilinear design.
double zeroPhaseGain(double f, double fc, int order, double fs = kFs)
{
    const double r = std::tan(kPi * f / fs) / std::tan(kPi * fc / fs);
    return 1.0 / (1.0 + std::pow(r, 2 * order));
}

//! F(0.95; 2, d2) in closed form: the F(2, d2) distribution's tail is (1 + 2 x / d2)^(-d2 / 2).
double f2Quantile95(double d2)
{
    return d2 / 2.0 * (std::pow(0.05, -2.0 / d2) - 1.0);
}

std::string thrown(const std::function<void()> &call)
{
    try {
        call();
    } catch (const std::invalid_argument &e) {
        return e.what();
    }
    return {};
}

} // namespace

class TestSway : public QObject
{
    Q_OBJECT

private slots:
    // A circle of radius r traversed k times: path length 2 pi r k (the sampled polygon's chords
    // exactly), mean velocity = length / duration; a vertical motion adds to the 3-D path only.
    void circlePathLength()
    {
        const double r = 20.0, f = 0.2, loops = 4.0, duration = loops / f; // 20 s
        const auto circle = [&](double t) {
            return Eigen::Vector3d(r * std::cos(2 * kPi * f * t), r * std::sin(2 * kPi * f * t),
                                   0.0);
        };
        const std::size_t n = std::size_t(std::lround(duration * kFs)) + 1;
        // On the 25 Hz grid the resampling is the identity; |H|^2 at 0.2 Hz differs from 1 by
        // 2e-17. Each step is a chord 2 r sin(pi f / fs); what remains is at the two ends: the odd
        // reflection flips the circle's curvature there and the filter rounds that kink by about
        // 2 r omega^2 / omega_c^2 = 0.016 mm over a few samples, changing the length by less than
        // 1e-5 of it (6e-6 seen).
        const SwayMeasures m = swayMeasures(prepareSway(sampled(kFs, n, circle), SwayFilter{}));
        const double chords = double(n - 1) * 2.0 * r * std::sin(kPi * f / kFs);
        QCOMPARE(m.samples, int(n));
        NEAR(m.duration, duration, 1e-9);
        NEAR(m.pathLength3d, chords, 1e-5 * chords);
        NEAR(m.pathLengthHorizontal, chords, 1e-5 * chords);
        // Chord against arc: 1 - sin(x) / x ~ x^2 / 6 = 1.05e-4 for x = pi f / fs, plus the ends'
        // 1e-5.
        NEAR(m.pathLength3d, 2 * kPi * r * loops, 1.2e-4 * 2 * kPi * r * loops);
        NEAR(m.meanVelocity3d, chords / duration, 1e-5 * chords / duration);
        NEAR(m.meanVelocityHorizontal, chords / duration, 1e-5 * chords / duration);

        // Recorded at 50 Hz: the 25 Hz points are interpolated on the 50 Hz chords, inside the
        // circle by at most r (1 - cos(pi f / 50)) = 7.9e-5 r, so the length is short by at most
        // that fraction.
        const SwayMeasures m50 =
            swayMeasures(prepareSway(sampled(50.0, 2 * n - 1, circle), SwayFilter{}));
        QCOMPARE(m50.samples, int(n));
        NEAR(m50.pathLength3d, chords, 9e-5 * chords); // plus the ends' 1e-5

        // A vertical sine of 5 mm at 0.5 Hz (|H|^2 - 1 = 3e-14 there): the 3-D chords are
        // sqrt(dxy^2 + dz^2) of the same samples; the horizontal length is unchanged.
        const auto helix = [&](double t) {
            Eigen::Vector3d p = circle(t);
            p.z() = 5.0 * std::sin(2 * kPi * 0.5 * t);
            return p;
        };
        const SwayPath raw = sampled(kFs, n, helix);
        double chords3d = 0.0;
        for (std::size_t k = 1; k < n; ++k)
            chords3d += (raw.points[k] - raw.points[k - 1]).norm();
        const SwayMeasures m3 = swayMeasures(prepareSway(raw, SwayFilter{}));
        QVERIFY(chords3d > 1.05 * chords); // the check below can tell the two apart
        NEAR(m3.pathLength3d, chords3d, 1e-5 * chords3d);
        NEAR(m3.pathLengthHorizontal, chords, 1e-5 * chords);
        NEAR(m3.meanVelocity3d, chords3d / duration, 1e-5 * chords3d / duration);
    }

    // The filter: a long steady sine comes out scaled by exactly the zero-phase Butterworth gain
    // 1 / (1 + (tan(pi f / fs) / tan(pi fc / fs))^(2 N)), with no phase shift, away from the
    // ends; designs of even and odd order.
    void filterMagnitude()
    {
        struct Design
        {
            int order;
            double cutoff;
        };
        for (const Design d : {Design{4, 10.0}, Design{3, 5.0}, Design{2, 2.0}, Design{1, 1.0}}) {
            for (const double f : {0.5, 1.0, 2.0, 5.0, 8.0, 10.0, 11.0, 12.0}) {
                const double duration = 200.0; // whole cycles of every f
                const std::size_t n = std::size_t(duration * kFs) + 1;
                const auto sine = [&](double t) {
                    return Eigen::Vector3d(std::sin(2 * kPi * f * t), 0.0, 0.0);
                };
                const SwayPath out =
                    prepareSway(sampled(kFs, n, sine), SwayFilter{kFs, d.cutoff, d.order});
                QCOMPARE(out.points.size(), n);
                const double gain = zeroPhaseGain(f, d.cutoff, d.order);
                // Away from the first and last 4 s the start-up has decayed below 1e-9 (the
                // slowest design, order 1 at 1 Hz, has its pole at 0.78: 0.78^100 = 1e-11), so
                // the output is gain * input plus one constant: the centring's shift by the mean
                // of the start-up transients (a few hundredths of the amplitude over some ten
                // samples at each end) over 5001 samples, below 1e-4 (1.4e-5 seen).
                double offset = 0.0;
                const std::size_t from = 100, to = n - 100;
                for (std::size_t k = from; k < to; ++k)
                    offset += out.points[k].x() - gain * sine(out.time[k]).x();
                offset /= double(to - from);
                double worst = 0.0;
                for (std::size_t k = from; k < to; ++k)
                    worst = std::max(
                        worst, std::abs(out.points[k].x() - offset - gain * sine(out.time[k]).x()));
                QVERIFY2(worst < 1e-9 && std::abs(offset) < 1e-4,
                         qPrintable(QStringLiteral(
                                        "order %1, fc %2 Hz, f %3 Hz: gain %4, worst %5, offset %6")
                                        .arg(d.order)
                                        .arg(d.cutoff)
                                        .arg(f)
                                        .arg(gain)
                                        .arg(worst)
                                        .arg(offset)));
            }
        }
        // At the cut-off the zero-phase run halves the amplitude (the single pass's -3 dB).
        NEAR(zeroPhaseGain(10.0, 10.0, 4), 0.5, 1e-15);
    }

    // A constant stays constant (so it is removed entirely by the centring), and the prepared
    // path's mean is zero on every axis.
    void constantAndMean()
    {
        const SwayPath still =
            sampled(40.0, 401, [](double) { return Eigen::Vector3d(100.0, -50.0, 870.0); });
        const SwayPath p = prepareSway(still, SwayFilter{});
        QCOMPARE(p.points.size(), std::size_t(251)); // 10 s at 25 Hz
        for (const auto &q : p.points)
            QVERIFY2(q.cwiseAbs().maxCoeff() < 1e-9, "a constant path is not still");

        const SwayPath moving = sampled(40.0, 401, [](double t) {
            return Eigen::Vector3d(100.0 + 3.0 * t, -50.0 + 4.0 * std::sin(t), 870.0 + t * t);
        });
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        const SwayPath q = prepareSway(moving, SwayFilter{});
        for (const auto &v : q.points)
            mean += v;
        mean /= double(q.points.size());
        // Rounding of values up to ~1000 mm summed over 251 samples.
        QVERIFY2(mean.cwiseAbs().maxCoeff() < 1e-10, "the prepared path is not centred");
    }

    // Uneven raw times are resampled by linear interpolation: a slow sine recorded at about
    // 20 Hz with jitter comes out on the 25 Hz grid within the interpolation error
    // (omega h)^2 / 8 of its amplitude, h the longest raw step.
    void resampling()
    {
        std::mt19937 gen(1313);
        std::uniform_real_distribution<double> jitter(-0.015, 0.015);
        const double f = 0.3, amplitude = 12.0, duration = 40.0; // 12 whole cycles
        SwayPath raw;
        for (int k = 0; k <= 800; ++k) {
            const double t = k == 0 || k == 800 ? k * 0.05 : k * 0.05 + jitter(gen);
            raw.time.push_back(t);
            raw.points.push_back({amplitude * std::sin(2 * kPi * f * t), 0.0, 0.0});
        }
        double longest = 0.0;
        for (std::size_t k = 1; k < raw.time.size(); ++k)
            longest = std::max(longest, raw.time[k] - raw.time[k - 1]);
        const SwayPath p = prepareSway(raw, SwayFilter{});
        QCOMPARE(p.time.size(), std::size_t(duration * kFs) + 1);
        NEAR(p.time.back(), duration, 1e-9);
        const double bound = std::pow(2 * kPi * f * longest, 2) / 8.0 * amplitude;
        for (std::size_t k = 0; k < p.time.size(); ++k)
            NEAR(p.points[k].x(), amplitude * std::sin(2 * kPi * f * p.time[k]), bound + 1e-6);
    }

    // The spectrum: three Hann segments of n / 2 samples (n = 1500 at 25 Hz: 750, bins of
    // 1/30 Hz); its integral is the variance (Parseval); a tone on a bin spreads 1/6, 2/3, 1/6 of
    // its power over three bins (the Hann window's transform), symmetric about it, so the mean and
    // median power frequencies are the tone's to rounding.
    void sineFrequencies()
    {
        const std::size_t n = 1500;
        const double bin = 1.0 / 30.0;
        const double f = 12 * bin; // 0.4 Hz
        const auto tone = [&](double t) {
            return Eigen::Vector3d(10.0 * std::sin(2 * kPi * f * t), 0.0, 0.0);
        };
        const SwayPath path = sampled(kFs, n, tone);
        const SwaySpectrum s = swaySpectrum(path);
        NEAR(s.binWidth, bin, 1e-12);
        QCOMPARE(s.frequency.size(), std::size_t(376));
        double integral = 0.0;
        for (double p : s.power)
            integral += p * s.binWidth;
        NEAR(integral, 10.0 * 10.0 / 2.0, 1e-9 * 50.0); // mm^2: the sine's variance
        NEAR(s.power[12] * s.binWidth, 2.0 / 3.0 * 50.0, 1e-9 * 50.0);
        NEAR(s.power[11] * s.binWidth, 1.0 / 6.0 * 50.0, 1e-9 * 50.0);

        const SwayMeasures m = swayMeasures(path);
        NEAR(m.meanFrequency, f, 1e-9);
        NEAR(m.medianFrequency, f, 1e-9);

        // The same tone on two axes with different amplitudes and phases: the summed spectrum
        // has the same shape.
        const SwayMeasures two = swayMeasures(sampled(kFs, n, [&](double t) {
            return Eigen::Vector3d(10.0 * std::sin(2 * kPi * f * t),
                                   3.0 * std::cos(2 * kPi * f * t), 0.0);
        }));
        NEAR(two.meanFrequency, f, 1e-9);
        NEAR(two.medianFrequency, f, 1e-9);

        // Through the whole preparation (filter gain 1 - 1e-15 at 0.4 Hz, start-up at the ends
        // of ~1e-8 of the amplitude): the same to 1e-6 Hz.
        const SwayMeasures prepared = swayMeasures(prepareSway(path, SwayFilter{}));
        NEAR(prepared.meanFrequency, f, 1e-6);
        NEAR(prepared.medianFrequency, f, 1e-6);

        // Off the bins (0.4 Hz + 0.37 bin, 0.5 Hz + 0.5 bin, 0.93 Hz = 27.9 bins) the tone's lobe
        // is sampled asymmetrically. Its power centroid stays on the tone (4e-6 bin seen; 1e-3
        // allowed); the median treats each bin's power as spread evenly over the bin, which is
        // exact on a bin and half-way between two (where the lobe is symmetric about a bin edge)
        // and off by up to 0.051 bin in between (at 0.3 and 0.7 bin off; 0.1 allowed).
        for (const double off : {12.37 * bin, 15.5 * bin, 0.93}) {
            const SwayMeasures o = swayMeasures(sampled(kFs, n, [&](double t) {
                return Eigen::Vector3d(0.0, 7.0 * std::sin(2 * kPi * off * t + 0.3), 0.0);
            }));
            NEAR(o.meanFrequency, off, 1e-3 * bin);
            NEAR(o.medianFrequency, off, 0.1 * bin);
        }
    }

    // Two tones on bins, 6 mm at 0.3 Hz and 10 mm at 0.8 Hz: powers 18 and 50 mm^2. The mean
    // frequency is their power-weighted mean; the median lies in the stronger tone's lobe,
    // which holds 50 / 68 > 1/2 of the power, at the point the Hann split 1/6, 2/3, 1/6 gives.
    void twoTones()
    {
        const double bin = 1.0 / 30.0, f1 = 9 * bin, f2 = 24 * bin;
        const double p1 = 6.0 * 6.0 / 2.0, p2 = 10.0 * 10.0 / 2.0;
        const SwayMeasures m = swayMeasures(sampled(kFs, 1500, [&](double t) {
            return Eigen::Vector3d(6.0 * std::sin(2 * kPi * f1 * t) +
                                       10.0 * std::sin(2 * kPi * f2 * t + 1.0),
                                   0.0, 0.0);
        }));
        NEAR(m.meanFrequency, (f1 * p1 + f2 * p2) / (p1 + p2), 1e-9);
        // Cumulative power below bin 24's lower edge: all of tone 1 and 1/6 of tone 2; bin 24
        // holds 2/3 of tone 2, spread evenly over [f2 - bin / 2, f2 + bin / 2].
        const double total = p1 + p2, below = p1 + p2 / 6.0, inBin = 2.0 / 3.0 * p2;
        const double median = f2 - bin / 2 + bin * (total / 2 - below) / inBin;
        NEAR(m.medianFrequency, median, 1e-9);
        QVERIFY(std::abs(m.medianFrequency - f2) < bin / 2);
    }

    // The ellipse's geometry on points evenly around a known ellipse (semi-axes A, B, rotated by
    // alpha, off-centre): their sample covariance is R diag(A^2, B^2) R^T n / (2 (n - 1)) exactly,
    // so the semi-axes are sqrt(A^2 n / (2 (n - 1)) c) with c = 2 F(0.95; 2, n - 2) (n - 1)
    // (n + 1) / (n (n - 2)), F in closed form.
    void ellipseGeometry()
    {
        for (const std::size_t n : {std::size_t(6), std::size_t(40)}) {
            const double a = 10.0, b = 4.0, alpha = 0.6;
            const Eigen::Vector2d centre(3.0, -2.0);
            SwayPath path;
            for (std::size_t k = 0; k < n; ++k) {
                const double th = 2 * kPi * double(k) / double(n);
                const Eigen::Vector2d u(a * std::cos(th), b * std::sin(th));
                const Eigen::Vector2d v =
                    centre + Eigen::Vector2d(std::cos(alpha) * u.x() - std::sin(alpha) * u.y(),
                                             std::sin(alpha) * u.x() + std::cos(alpha) * u.y());
                path.time.push_back(double(k) / kFs);
                path.points.push_back({v.x(), v.y(), 0.5 * std::sin(3 * th)});
            }
            const double dn = double(n);
            const double c = 2.0 * f2Quantile95(dn - 2) * (dn - 1) * (dn + 1) / (dn * (dn - 2));
            const double major = std::sqrt(a * a * dn / (2 * (dn - 1)) * c);
            const double minor = std::sqrt(b * b * dn / (2 * (dn - 1)) * c);
            const ConfidenceEllipse e = swayMeasures(path).ellipse;
            NEAR(e.centre.x(), centre.x(), 1e-12);
            NEAR(e.centre.y(), centre.y(), 1e-12);
            NEAR(e.major, major, 1e-9 * major);
            NEAR(e.minor, minor, 1e-9 * minor);
            NEAR(e.angle, alpha, 1e-9);
            NEAR(e.area, kPi * major * minor, 1e-9 * kPi * major * minor);
        }
        // F(0.95; 2, 4) = 6.944 (printed tables): the closed form used above.
        NEAR(f2Quantile95(4), 6.944, 5e-4);

        // The same ellipse turned by a right angle: the major axis at alpha - pi/2, within
        // (-pi/2, pi/2].
        SwayPath turned;
        for (int k = 0; k < 40; ++k) {
            const double th = 2 * kPi * k / 40.0;
            turned.time.push_back(k / kFs);
            turned.points.push_back({-4.0 * std::sin(th), 10.0 * std::cos(th), 0.0});
        }
        NEAR(swayMeasures(turned).ellipse.angle, kPi / 2, 1e-9);
    }

    // The ellipsoid's F(0.95; 3, n - 3) against a printed table value: for n = 13, F(0.95; 3, 10)
    // = 3.708 (NIST/SEMATECH e-Handbook of Statistical Methods, 1.3.6.7.3, upper critical values
    // of the F distribution). Volume 4/3 pi sqrt(det S) (3 F (n - 1) (n + 1) / (n (n - 3)))^(3/2),
    // S the sample covariance computed here; the table's 4 digits give 1.4e-4 in F, 2e-4 in the
    // volume.
    void ellipsoidVolumeTable()
    {
        std::mt19937 gen(77);
        std::normal_distribution<double> normal(0.0, 5.0);
        SwayPath path;
        for (int k = 0; k < 13; ++k) {
            path.time.push_back(k / kFs);
            path.points.push_back({normal(gen), normal(gen) + 0.3 * k, normal(gen)});
        }
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        for (const auto &p : path.points)
            mean += p;
        mean /= 13.0;
        Eigen::Matrix3d s = Eigen::Matrix3d::Zero();
        for (const auto &p : path.points)
            s += (p - mean) * (p - mean).transpose();
        s /= 12.0;
        const double n = 13.0, f = 3.708;
        const double volume = 4.0 / 3.0 * kPi * std::sqrt(s.determinant()) *
                              std::pow(3.0 * f * (n - 1) * (n + 1) / (n * (n - 3)), 1.5);
        NEAR(swayMeasures(path).ellipsoidVolume95, volume, 2.5e-4 * volume);
    }

    // Seeded Gaussian data with a known covariance (sigmas 8, 4, 3 mm; correlations 0.5, 0.2,
    // 0.3): the area and volume within sampling error of the formulas with the true covariance;
    // about 95 % of the points inside the ellipse; RMS near the sigmas, ranges plausible.
    void gaussianSample()
    {
        Eigen::Matrix3d sigma;
        sigma << 64.0, 16.0, 4.8, //
            16.0, 16.0, 3.6,      //
            4.8, 3.6, 9.0;
        const Eigen::Matrix3d l = sigma.llt().matrixL();
        std::mt19937 gen(20261216);
        std::normal_distribution<double> normal;
        const int n = 20000;
        SwayPath path;
        for (int k = 0; k < n; ++k) {
            const Eigen::Vector3d z(normal(gen), normal(gen), normal(gen));
            path.time.push_back(k / kFs);
            path.points.push_back(Eigen::Vector3d(1.0, 2.0, 3.0) + l * z);
        }
        const SwayMeasures m = swayMeasures(path);
        const double dn = n;

        // sqrt(det S) has a relative standard deviation of about sqrt(p / (2 n)): 0.71 % for the
        // ellipse, 0.87 % for the ellipsoid; 3 % and 3.5 % are 4 of them.
        const double area = 2 * kPi * f2Quantile95(dn - 2) *
                            std::sqrt(sigma.topLeftCorner<2, 2>().determinant()) * (dn + 1) *
                            (dn - 1) / (dn * (dn - 2));
        NEAR(m.ellipse.area, area, 0.03 * area);
        // F(0.95; 3, 19997) by its limit chi^2(0.95; 3) / 3 = 7.8147 / 3 (printed tables); the
        // two differ by ~1e-4, far inside the sampling error.
        const double f3 = 7.8147 / 3.0;
        const double volume = 4.0 / 3.0 * kPi * std::sqrt(sigma.determinant()) *
                              std::pow(3 * f3 * (dn - 1) * (dn + 1) / (dn * (dn - 3)), 1.5);
        NEAR(m.ellipsoidVolume95, volume, 0.035 * volume);

        // The major axis of the true covariance at 1/2 atan2(2 s_xy, s_xx - s_yy); the estimate's
        // standard deviation is sqrt(l1 l2 / n) / (l1 - l2) = 0.0035 rad: 0.02 is 6 of them.
        NEAR(m.ellipse.angle, 0.5 * std::atan2(2 * 16.0, 64.0 - 16.0), 0.02);
        NEAR(m.ellipse.centre.x(), 1.0, 0.3); // 6 standard errors 8 / sqrt(n)
        NEAR(m.ellipse.centre.y(), 2.0, 0.3);

        // The fraction of points inside the drawn ellipse: 95 % with a binomial standard
        // deviation of 0.15 %; 1 % allows for that and the ellipse's own sampling error.
        int inside = 0;
        const double ca = std::cos(m.ellipse.angle), sa = std::sin(m.ellipse.angle);
        for (const auto &p : path.points) {
            const Eigen::Vector2d d = p.head<2>() - m.ellipse.centre;
            const double u = ca * d.x() + sa * d.y(), v = -sa * d.x() + ca * d.y();
            if (std::pow(u / m.ellipse.major, 2) + std::pow(v / m.ellipse.minor, 2) <= 1.0)
                ++inside;
        }
        NEAR(inside / dn, 0.95, 0.01);

        // RMS about the mean estimates sigma with a relative standard deviation 1 / sqrt(2 n) =
        // 0.5 %; 3 % is 6 of them. The range of 20000 normal values is 7.8 sigma on average and
        // below 6 or above 10 sigma with negligible probability.
        const Eigen::Vector3d sd(8.0, 4.0, 3.0);
        for (int a = 0; a < 3; ++a) {
            NEAR(m.rms[a], sd[a], 0.03 * sd[a]);
            QVERIFY(m.range[a] > 6.0 * sd[a] && m.range[a] < 10.0 * sd[a]);
        }
    }

    // A path that does not move: lengths, area and volume zero, frequencies NaN (no power in the
    // band), nothing thrown.
    void stillPath()
    {
        const SwayMeasures m =
            swayMeasures(sampled(kFs, 100, [](double) { return Eigen::Vector3d::Zero(); }));
        QCOMPARE(m.pathLength3d, 0.0);
        QCOMPARE(m.ellipse.area, 0.0);
        QCOMPARE(m.ellipsoidVolume95, 0.0);
        QVERIFY(std::isnan(m.meanFrequency));
        QVERIFY(std::isnan(m.medianFrequency));
    }

    // Bad input throws std::invalid_argument with a message naming the field and the value.
    void badInput()
    {
        const auto line = [](double t) { return Eigen::Vector3d(t, 0.0, 0.0); };
        const SwayFilter filter;
        QVERIFY(thrown([&] { prepareSway(sampled(kFs, 1, line), filter); }).find("1 points") !=
                std::string::npos);
        SwayPath mismatch = sampled(kFs, 10, line);
        mismatch.points.pop_back();
        QVERIFY(thrown([&] { prepareSway(mismatch, filter); }).find("10 times but 9 points") !=
                std::string::npos);
        SwayPath backwards = sampled(kFs, 10, line);
        backwards.time[5] = 0.1;
        QVERIFY(thrown([&] { prepareSway(backwards, filter); }).find("time 5 (0.1 s)") !=
                std::string::npos);
        SwayPath repeated = sampled(kFs, 10, line);
        repeated.time[5] = repeated.time[4];
        QVERIFY(!thrown([&] { prepareSway(repeated, filter); }).empty());
        SwayPath nan = sampled(kFs, 10, line);
        nan.points[3].y() = std::numeric_limits<double>::quiet_NaN();
        QVERIFY(thrown([&] { prepareSway(nan, filter); }).find("point 3") != std::string::npos);
        SwayPath infinite = sampled(kFs, 10, line);
        infinite.time[9] = std::numeric_limits<double>::infinity();
        QVERIFY(thrown([&] { prepareSway(infinite, filter); }).find("time 9 is inf") !=
                std::string::npos);
        QVERIFY(thrown([&] {
                    prepareSway(sampled(1000.0, 10, line), filter);
                }).find("less than one") != std::string::npos);
        QVERIFY(thrown([&] {
                    prepareSway(sampled(kFs, 10, line), SwayFilter{25.0, 12.5, 4});
                }).find("cut-off 12.5 Hz") != std::string::npos);
        QVERIFY(thrown([&] {
                    prepareSway(sampled(kFs, 10, line), SwayFilter{25.0, 10.0, 0});
                }).find("order 0") != std::string::npos);
        QVERIFY(thrown([&] {
                    prepareSway(sampled(kFs, 10, line), SwayFilter{25.0, 10.0, 9});
                }).find("order 9") != std::string::npos);
        QVERIFY(thrown([&] {
                    prepareSway(sampled(kFs, 10, line), SwayFilter{0.0, 10.0, 4});
                }).find("rate 0 Hz") != std::string::npos);

        QVERIFY(thrown([&] { swayMeasures(sampled(kFs, 3, line)); }).find("3 points") !=
                std::string::npos);
        QVERIFY(thrown([&] { swayMeasures(sampled(kFs, 4, line)); }).empty()); // 4 are enough
        SwayPath uneven = sampled(kFs, 10, line);
        uneven.time[4] += 0.01;
        QVERIFY(thrown([&] { swayMeasures(uneven); }).find("not evenly sampled") !=
                std::string::npos);
        QVERIFY(thrown([&] { swaySpectrum(uneven); }).find("not evenly sampled") !=
                std::string::npos);
        QVERIFY(thrown([&] { swayMeasures(nan); }).find("point 3") != std::string::npos);
        QVERIFY(thrown([&] { swayMeasures(backwards); }).find("time 5") != std::string::npos);
    }
};

QTEST_APPLESS_MAIN(TestSway)
#include "tst_sway.moc"
