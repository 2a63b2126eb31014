// Sway measures of posturography (issue 13). The formulas, their sources and every choice made
// here (the filter's padding, the spectrum's segments and band) are in docs/assessment.md.
#include "planner/sway.h"

#include <Eigen/Eigenvalues>
#include <unsupported/Eigen/FFT>

#include <boost/math/distributions/fisher_f.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

namespace bs::planner {

namespace {

[[noreturn]] void fail(const std::string &message)
{
    throw std::invalid_argument("sway: " + message);
}

std::string number(double value)
{
    std::ostringstream s;
    s.precision(10);
    s << value;
    return s.str();
}

//! Sizes equal, at least `minimum` points, every value finite, times strictly increasing.
void checkPath(const SwayPath &path, std::size_t minimum, const char *what)
{
    if (path.time.size() != path.points.size())
        fail(std::string(what) + " has " + std::to_string(path.time.size()) + " times but " +
             std::to_string(path.points.size()) + " points");
    if (path.time.size() < minimum)
        fail(std::string(what) + " has " + std::to_string(path.time.size()) + " points; at least " +
             std::to_string(minimum) + " are needed");
    for (std::size_t i = 0; i < path.time.size(); ++i) {
        if (!std::isfinite(path.time[i]))
            fail(std::string(what) + ": time " + std::to_string(i) + " is " + number(path.time[i]));
        if (!path.points[i].allFinite())
            fail(std::string(what) + ": point " + std::to_string(i) + " (time " +
                 number(path.time[i]) + " s) is not finite");
        if (i > 0 && !(path.time[i] > path.time[i - 1]))
            fail(std::string(what) + ": time " + std::to_string(i) + " (" + number(path.time[i]) +
                 " s) is not after time " + std::to_string(i - 1) + " (" +
                 number(path.time[i - 1]) + " s)");
    }
}

//! The step of an evenly sampled (prepared) path [s].
double evenStep(const SwayPath &path)
{
    const std::size_t n = path.time.size();
    const double step = (path.time.back() - path.time.front()) / double(n - 1);
    for (std::size_t i = 1; i < n; ++i) {
        const double d = path.time[i] - path.time[i - 1];
        if (std::abs(d - step) > 1e-6 * step)
            fail("the prepared path is not evenly sampled: step " + std::to_string(i) + " is " +
                 number(d) + " s, the mean step " + number(step) + " s (use prepareSway)");
    }
    return step;
}

//! One second-order section, transposed direct form II, a0 = 1.
struct Biquad
{
    double b0 = 1.0, b1 = 0.0, b2 = 0.0, a1 = 0.0, a2 = 0.0;
};

//! The Butterworth low-pass of `order` at `cutoff` (a fraction of the sampling rate) as
//! second-order sections: the analogue prototype's poles on the unit circle, pre-warped to
//! tan(pi fc / fs) and mapped by the bilinear transform s = (1 - 1/z) / (1 + 1/z), so that
//! |H(e^jw)|^2 = 1 / (1 + (tan(w / 2) / tan(pi fc / fs))^(2 order)) exactly.
std::vector<Biquad> butterworthLowPass(int order, double cutoff)
{
    const double w = std::tan(std::numbers::pi * cutoff);
    std::vector<Biquad> sections;
    for (int k = 0; k < order / 2; ++k) {
        // The prototype's poles -sin(phi) +- j cos(phi) times w: s^2 + 2 w sin(phi) s + w^2.
        const double phi = std::numbers::pi * double(2 * k + 1) / double(2 * order);
        const double c = 2.0 * std::sin(phi) * w;
        const double a0 = 1.0 + c + w * w;
        Biquad q;
        q.b0 = w * w / a0;
        q.b1 = 2.0 * w * w / a0;
        q.b2 = w * w / a0;
        q.a1 = (2.0 * w * w - 2.0) / a0;
        q.a2 = (1.0 - c + w * w) / a0;
        sections.push_back(q);
    }
    if (order % 2 == 1) { // the real pole s = -w: w / (s + w)
        const double a0 = 1.0 + w;
        Biquad q;
        q.b0 = w / a0;
        q.b1 = w / a0;
        q.a1 = (w - 1.0) / a0;
        sections.push_back(q);
    }
    return sections;
}

//! Runs the sections over `x` in place, each starting in its steady state for a constant input
//! equal to x[0] (scipy's lfilter_zi): a constant passes through unchanged.
void runSections(const std::vector<Biquad> &sections, std::vector<double> &x)
{
    double level = x.front(); // the steady input of the current section
    for (const Biquad &q : sections) {
        const double gain = (q.b0 + q.b1 + q.b2) / (1.0 + q.a1 + q.a2);
        const double out = gain * level;
        double s1 = out - q.b0 * level;
        double s2 = q.b2 * level - q.a2 * out;
        for (double &v : x) {
            const double in = v;
            v = q.b0 * in + s1;
            s1 = q.b1 * in - q.a1 * v + s2;
            s2 = q.b2 * in - q.a2 * v;
        }
        level = out;
    }
}

//! Zero-phase filtering as scipy's filtfilt(b, a, x) with its defaults: `x` extended at both ends
//! by its odd reflection (2 x[0] - x[pad..1], 2 x[n-1] - x[n-2..n-1-pad]) of pad = 3 (order + 1)
//! samples (fewer when x is shorter), run forwards and backwards from steady states.
std::vector<double> filtfilt(const std::vector<Biquad> &sections, int order,
                             const std::vector<double> &x)
{
    const std::size_t n = x.size();
    const std::size_t pad = std::min<std::size_t>(std::size_t(3 * (order + 1)), n - 1);
    std::vector<double> e;
    e.reserve(n + 2 * pad);
    for (std::size_t i = pad; i >= 1; --i)
        e.push_back(2.0 * x.front() - x[i]);
    e.insert(e.end(), x.begin(), x.end());
    for (std::size_t i = 1; i <= pad; ++i)
        e.push_back(2.0 * x.back() - x[n - 1 - i]);
    runSections(sections, e);
    std::reverse(e.begin(), e.end());
    runSections(sections, e);
    std::reverse(e.begin(), e.end());
    return {e.begin() + std::ptrdiff_t(pad), e.begin() + std::ptrdiff_t(pad + n)};
}

//! The upper 95 % point of Fisher's F distribution with (d1, d2) degrees of freedom.
double fQuantile95(int d1, int d2)
{
    const boost::math::fisher_f_distribution<double> f(d1, d2);
    return boost::math::quantile(f, 0.95);
}

//! The sample covariance (divisor n - 1) and the mean of the first Dims coordinates.
template <int Dims>
Eigen::Matrix<double, Dims, Dims> covariance(const std::vector<Eigen::Vector3d> &points,
                                             Eigen::Matrix<double, Dims, 1> *mean)
{
    Eigen::Matrix<double, Dims, 1> m = Eigen::Matrix<double, Dims, 1>::Zero();
    for (const auto &p : points)
        m += p.head<Dims>();
    m /= double(points.size());
    Eigen::Matrix<double, Dims, Dims> c = Eigen::Matrix<double, Dims, Dims>::Zero();
    for (const auto &p : points) {
        const Eigen::Matrix<double, Dims, 1> d = p.head<Dims>() - m;
        c += d * d.transpose();
    }
    *mean = m;
    return c / double(points.size() - 1);
}

//! The smallest integer >= n whose only prime factors are 2, 3 and 5 (a fast FFT length).
std::size_t smoothLength(std::size_t n)
{
    for (;; ++n) {
        std::size_t m = n;
        for (std::size_t p : {2u, 3u, 5u})
            while (m % p == 0)
                m /= p;
        if (m == 1)
            return n;
    }
}

//! The mean and median power frequency over [kSpectrumLowHz, kSpectrumHighHz]: the bins whose
//! centres lie in the band, each bin's power spread evenly over its width for the median.
std::pair<double, double> powerFrequencies(const SwaySpectrum &s)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    double total = 0.0, moment = 0.0;
    std::vector<std::size_t> band;
    for (std::size_t k = 0; k < s.frequency.size(); ++k) {
        if (s.frequency[k] < kSpectrumLowHz || s.frequency[k] > kSpectrumHighHz)
            continue;
        band.push_back(k);
        total += s.power[k];
        moment += s.frequency[k] * s.power[k];
    }
    if (!(total > 0.0))
        return {nan, nan};
    double below = 0.0;
    for (std::size_t k : band) {
        if (below + s.power[k] >= 0.5 * total) {
            const double into = (0.5 * total - below) / s.power[k];
            return {moment / total, s.frequency[k] + (into - 0.5) * s.binWidth};
        }
        below += s.power[k];
    }
    return {moment / total, s.frequency[band.back()] + 0.5 * s.binWidth}; // rounding only
}

} // namespace

SwayPath prepareSway(const SwayPath &raw, const SwayFilter &filter)
{
    if (!(std::isfinite(filter.resampleHz) && filter.resampleHz > 0.0))
        fail("resampling rate " + number(filter.resampleHz) + " Hz is not positive");
    if (!(std::isfinite(filter.cutoffHz) && filter.cutoffHz > 0.0 &&
          filter.cutoffHz < 0.5 * filter.resampleHz))
        fail("cut-off " + number(filter.cutoffHz) + " Hz is not between 0 and half the " +
             number(filter.resampleHz) + " Hz resampling rate");
    if (filter.order < 1 || filter.order > 8)
        fail("filter order " + std::to_string(filter.order) + " is not 1 to 8");
    checkPath(raw, 2, "the raw path");

    const double t0 = raw.time.front();
    const double step = 1.0 / filter.resampleHz;
    // Whole steps up to the last time (1e-9 of a step of slack for times written rounded).
    const auto steps = std::size_t(std::floor((raw.time.back() - t0) * filter.resampleHz + 1e-9));
    if (steps < 1)
        fail("the raw path spans " + number(raw.time.back() - t0) + " s, less than one " +
             number(step) + " s resampling step");

    SwayPath out;
    const std::size_t n = steps + 1;
    out.time.resize(n);
    std::array<std::vector<double>, 3> axes;
    for (auto &a : axes)
        a.resize(n);
    std::size_t j = 0; // raw interval [j, j + 1] holding t
    for (std::size_t k = 0; k < n; ++k) {
        const double t = t0 + double(k) * step;
        out.time[k] = t;
        while (j + 2 < raw.time.size() && raw.time[j + 1] < t)
            ++j;
        const double u = std::clamp((t - raw.time[j]) / (raw.time[j + 1] - raw.time[j]), 0.0, 1.0);
        const Eigen::Vector3d p = (1.0 - u) * raw.points[j] + u * raw.points[j + 1];
        for (int a = 0; a < 3; ++a)
            axes[std::size_t(a)][k] = p[a];
    }

    const auto sections = butterworthLowPass(filter.order, filter.cutoffHz / filter.resampleHz);
    for (auto &a : axes) {
        a = filtfilt(sections, filter.order, a);
        double mean = 0.0;
        for (double v : a)
            mean += v;
        mean /= double(n);
        for (double &v : a)
            v -= mean;
    }
    out.points.resize(n);
    for (std::size_t k = 0; k < n; ++k)
        out.points[k] = {axes[0][k], axes[1][k], axes[2][k]};
    return out;
}

namespace {

//! swaySpectrum() of a checked path sampled at fs [Hz].
SwaySpectrum welchSpectrum(const SwayPath &prepared, double fs)
{
    const std::size_t n = prepared.time.size();
    // Welch: three Hann segments of L >= n / 2 samples (Duarte's psd.py takes n / 2), at the
    // start, the middle and the end, so that they overlap by at least half and cover the path.
    const std::size_t length = smoothLength((n + 1) / 2);
    const std::size_t bins = length / 2 + 1;
    std::vector<double> window(length);
    double windowPower = 0.0;
    for (std::size_t i = 0; i < length; ++i) {
        // The periodic Hann window (scipy's get_window('hann')).
        window[i] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * double(i) / double(length));
        windowPower += window[i] * window[i];
    }
    SwaySpectrum s;
    s.binWidth = fs / double(length);
    s.frequency.resize(bins);
    s.power.assign(bins, 0.0);
    for (std::size_t k = 0; k < bins; ++k)
        s.frequency[k] = double(k) * s.binWidth;

    Eigen::FFT<double> fft;
    fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
    const std::size_t starts[3] = {0, (n - length) / 2, n - length};
    std::vector<double> segment(length);
    std::vector<std::complex<double>> spectrum;
    for (std::size_t start : starts) {
        for (int a = 0; a < 3; ++a) {
            double mean = 0.0; // each segment's mean removed (scipy's detrend='constant')
            for (std::size_t i = 0; i < length; ++i)
                mean += prepared.points[start + i][a];
            mean /= double(length);
            for (std::size_t i = 0; i < length; ++i)
                segment[i] = (prepared.points[start + i][a] - mean) * window[i];
            fft.fwd(spectrum, segment);
            for (std::size_t k = 0; k < bins; ++k) {
                // One-sided density: bins other than 0 and Nyquist hold both signs' power.
                const bool single = k == 0 || (length % 2 == 0 && k == bins - 1);
                s.power[k] += (single ? 1.0 : 2.0) * std::norm(spectrum[k]) / (fs * windowPower);
            }
        }
    }
    for (double &p : s.power)
        p /= 3.0;
    return s;
}

} // namespace

SwaySpectrum swaySpectrum(const SwayPath &prepared)
{
    checkPath(prepared, 4, "the prepared path");
    return welchSpectrum(prepared, 1.0 / evenStep(prepared));
}

SwayMeasures swayMeasures(const SwayPath &prepared)
{
    checkPath(prepared, 4, "the prepared path");
    const double fs = 1.0 / evenStep(prepared);
    const auto &p = prepared.points;
    const std::size_t n = p.size();
    const double dn = double(n);

    SwayMeasures m;
    m.samples = int(n);
    m.duration = prepared.time.back() - prepared.time.front();
    for (std::size_t i = 1; i < n; ++i) {
        const Eigen::Vector3d d = p[i] - p[i - 1];
        m.pathLength3d += d.norm();
        m.pathLengthHorizontal += d.head<2>().norm();
    }
    m.meanVelocity3d = m.pathLength3d / m.duration;
    m.meanVelocityHorizontal = m.pathLengthHorizontal / m.duration;

    Eigen::Vector3d lo = p.front(), hi = p.front(), mean = Eigen::Vector3d::Zero();
    for (const auto &q : p) {
        lo = lo.cwiseMin(q);
        hi = hi.cwiseMax(q);
        mean += q;
    }
    mean /= dn;
    Eigen::Vector3d square = Eigen::Vector3d::Zero();
    for (const auto &q : p)
        square += (q - mean).cwiseAbs2();
    m.rms = (square / dn).cwiseSqrt(); // about the mean, divisor n (Quijoux et al.)
    m.range = hi - lo;

    // The 95 % prediction ellipse (p = 2) and ellipsoid (p = 3) of the sample covariance S:
    // semi-axes sqrt(lambda_i F(0.95; p, n - p) p (n - 1) (n + 1) / (n (n - p))) (Chew 1966;
    // Duarte's hyperellipsoid.py).
    Eigen::Vector2d centre;
    const Eigen::Matrix2d s2 = covariance<2>(p, &centre);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> e2(s2);
    const double c2 =
        fQuantile95(2, int(n) - 2) * 2.0 * (dn - 1.0) * (dn + 1.0) / (dn * (dn - 2.0));
    const Eigen::Vector2d l2 = e2.eigenvalues().cwiseMax(0.0); // ascending
    m.ellipse.centre = centre;
    m.ellipse.major = std::sqrt(l2[1] * c2);
    m.ellipse.minor = std::sqrt(l2[0] * c2);
    const Eigen::Vector2d axis = e2.eigenvectors().col(1);
    double angle = std::atan2(axis.y(), axis.x());
    if (angle <= -std::numbers::pi / 2)
        angle += std::numbers::pi;
    else if (angle > std::numbers::pi / 2)
        angle -= std::numbers::pi;
    m.ellipse.angle = angle;
    m.ellipse.area = std::numbers::pi * m.ellipse.major * m.ellipse.minor;

    Eigen::Vector3d centre3;
    const Eigen::Matrix3d s3 = covariance<3>(p, &centre3);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> e3(s3, Eigen::EigenvaluesOnly);
    const double c3 =
        fQuantile95(3, int(n) - 3) * 3.0 * (dn - 1.0) * (dn + 1.0) / (dn * (dn - 3.0));
    const Eigen::Vector3d l3 = e3.eigenvalues().cwiseMax(0.0);
    m.ellipsoidVolume95 = 4.0 / 3.0 * std::numbers::pi * std::sqrt(l3[0] * c3) *
                          std::sqrt(l3[1] * c3) * std::sqrt(l3[2] * c3);

    std::tie(m.meanFrequency, m.medianFrequency) = powerFrequencies(welchSpectrum(prepared, fs));
    return m;
}

} // namespace bs::planner
