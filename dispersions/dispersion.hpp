#pragma once
/// \file
/// A dispersion of one numeric mission parameter, addressed by its key path, and its
/// application to the nominal value.
#include <cstdint>
#include <string>

#include "dispersions/distributions.hpp"

namespace fp::dispersions {

/// How a draw modifies the nominal value.
enum class Mode {
  absolute,  ///< value = nominal + draw (the draw is an offset in the parameter's units)
  relative,  ///< value = nominal * (1 + draw) (the draw is a fraction: 0.02 means +2 %)
  value,     ///< value = draw (the distribution is the parameter's own)
};

/// Applies `draw` to `nominal` according to `mode` (see Mode).
double perturb(double nominal, double draw, Mode mode);

/// Distribution on the parameter at `key_path` (e.g. "stages[1].engine.isp"), applied in `mode`.
struct Dispersion {
  std::string key_path;
  Distribution distribution;
  Mode mode = Mode::absolute;
};

/// What was applied in one run, to be stored with the run's result.
struct AppliedDispersion {
  std::string key_path;
  double nominal = 0;
  double draw = 0;
  double value = 0;
};

/// Draws the dispersion of run `run` of the campaign seeded `seed`: the first word of
/// Stream(seed, run, substream_id(key_path)). A pure function of its arguments, so a run can be
/// replayed alone and adding or reordering dispersions leaves the other draws unchanged.
AppliedDispersion apply(const Dispersion& dispersion, double nominal, std::uint64_t seed,
                        std::uint64_t run);

}  // namespace fp::dispersions
