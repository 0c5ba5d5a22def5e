#include "dispersions/dispersion.hpp"

namespace fp::dispersions {

double perturb(double nominal, double draw, Mode mode) {
  switch (mode) {
    case Mode::relative: return nominal * (1.0 + draw);
    case Mode::value: return draw;
    case Mode::absolute: break;
  }
  return nominal + draw;
}

AppliedDispersion apply(const Dispersion& dispersion, double nominal, std::uint64_t seed,
                        std::uint64_t run) {
  Stream stream(seed, run, substream_id(dispersion.key_path));
  const double draw = sample(dispersion.distribution, stream);
  return {dispersion.key_path, nominal, draw, perturb(nominal, draw, dispersion.mode)};
}

}  // namespace fp::dispersions
