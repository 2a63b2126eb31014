// Sway measures of posturography on the estimated centre of gravity (issue 13; formulas and their
// sources in docs/assessment.md). A path is a series of 3-D points [mm] in the platform's base
// axes (x forward, y left, z up): "horizontal" is the x-y plane. No Qt.
//
// Bad input is a precondition violation: prepareSway(), swaySpectrum() and swayMeasures() throw
// std::invalid_argument with a message naming the field and the value (sizes that differ, too
// few points, a non-finite time or coordinate, times not strictly increasing, a filter out of
// range, a prepared path not evenly sampled). They never return a half-computed result.
#pragma once

#include <Eigen/Core>

#include <vector>

namespace bs::planner {

//! A path sampled at times `time` [s] (strictly increasing, not necessarily even).
struct SwayPath
{
    std::vector<double> time;            //!< [s]
    std::vector<Eigen::Vector3d> points; //!< [mm], one per time
};

//! How a raw path is prepared before the measures, as posturography does (docs/assessment.md):
//! resampled evenly at `resampleHz` by linear interpolation, low-passed by a Butterworth filter of
//! `order` at `cutoffHz` run forwards and backwards (zero phase), then centred on its mean.
struct SwayFilter
{
    double resampleHz = 25.0;
    double cutoffHz = 10.0; //!< below resampleHz / 2
    int order = 4;          //!< of the Butterworth design, 1 to 8
    bool operator==(const SwayFilter &) const = default;
};

//! The path prepared for the measures: even at filter.resampleHz, filtered, centred. Needs at
//! least 2 points spanning at least one resampling step. The prepared times are the raw path's
//! first time plus whole resampling steps, up to its last time.
SwayPath prepareSway(const SwayPath &raw, const SwayFilter &filter);

//! The 95 % confidence ellipse of the horizontal path (for drawing it): centre, semi-axes and
//! the angle of the major axis from x towards y.
struct ConfidenceEllipse
{
    Eigen::Vector2d centre = Eigen::Vector2d::Zero(); //!< [mm]
    double major = 0.0;                               //!< semi-axis [mm]
    double minor = 0.0;                               //!< semi-axis [mm]
    double angle = 0.0;                               //!< [rad], in (-pi/2, pi/2]
    double area = 0.0;                                //!< pi * major * minor [mm^2]
};

struct SwayMeasures
{
    int samples = 0;                                 //!< of the prepared path
    double duration = 0.0;                           //!< [s]
    double pathLength3d = 0.0;                       //!< sum |dp| [mm]
    double pathLengthHorizontal = 0.0;               //!< sum |d(x, y)| [mm]
    double meanVelocity3d = 0.0;                     //!< pathLength3d / duration [mm/s]
    double meanVelocityHorizontal = 0.0;             //!< [mm/s]
    Eigen::Vector3d rms = Eigen::Vector3d::Zero();   //!< per axis, about the mean [mm]
    Eigen::Vector3d range = Eigen::Vector3d::Zero(); //!< per axis, max - min [mm]
    ConfidenceEllipse ellipse;                       //!< horizontal, 95 %
    double ellipsoidVolume95 = 0.0;                  //!< 3-D 95 % confidence ellipsoid [mm^3]
    //! Mean power frequency [Hz] over kSpectrumLowHz..kSpectrumHighHz of swaySpectrum(); NaN
    //! when that band holds no power (a still path, or one too short to resolve the band).
    double meanFrequency = 0.0;
    //! Frequency below which half the band's power lies [Hz]; NaN like meanFrequency.
    double medianFrequency = 0.0;
};

//! The measures of a prepared path (prepareSway()); at least 4 points (the ellipsoid's F
//! quantile needs n > 3), evenly sampled (to 1e-6 of a step).
SwayMeasures swayMeasures(const SwayPath &prepared);

//! The band of the spectral measures (Quijoux et al. 2021's): below it lies drift, above it
//! noise [Hz].
inline constexpr double kSpectrumLowHz = 0.15;
inline constexpr double kSpectrumHighHz = 5.0;

//! The power spectral density of a prepared path: Welch's method with three Hann-windowed
//! segments (docs/assessment.md), one-sided, the sum of the three axes' spectra.
struct SwaySpectrum
{
    std::vector<double> frequency; //!< [Hz], 0 to the Nyquist frequency in steps of binWidth
    std::vector<double> power;     //!< [mm^2/Hz], one per frequency
    double binWidth = 0.0;         //!< [Hz]
};

//! The spectrum swayMeasures() takes its frequencies from (for plotting and checking it); the
//! same preconditions as swayMeasures().
SwaySpectrum swaySpectrum(const SwayPath &prepared);

} // namespace bs::planner
