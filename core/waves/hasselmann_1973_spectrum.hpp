// Sea-state spectra from a significant wave height and a peak period:
// JONSWAP (Hasselmann et al. 1973) and Pierson-Moskowitz (1964), the latter
// as JONSWAP with peak enhancement gamma = 1 (Bretschneider's form in Hs and
// Tp; DNV-RP-C205 2010, sec. 3.5.5).
//
//   S(f) = C f^-5 exp(-5/4 (fp/f)^4) gamma^r,
//   r = exp(-(f - fp)^2 / (2 sigma^2 fp^2)), sigma = 0.07 (f <= fp), 0.09 (f > fp),
//
// with C set so that the spectrum's zeroth moment over the frequencies used is
// m0 = Hs^2 / 16 (Hm0 = 4 sqrt(m0)): the normalisation is done numerically by
// wave_components.hpp over the discrete components, not by an approximate
// closed form in gamma.
#pragma once

namespace flotsam {

// The shape of a spectrum, without its scale: f^-5 exp(-5/4 (fp/f)^4) gamma^r
// (f, fp in Hz; 0 for f <= 0). Multiply by C to get m^2/Hz.
double jonswap_shape(double f, double peak_frequency, double gamma);

}  // namespace flotsam
