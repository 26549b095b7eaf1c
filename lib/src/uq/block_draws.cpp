#include "acda/uq/block_draws.hpp"

#include <algorithm>
#include <cmath>

namespace acda::uq {
namespace {

constexpr int kLayers = 256;
constexpr double kTailStart = 3.6541528853610088;  // r: where the base layer's tail begins
constexpr double kLayerArea = 0.00492867323399;    // v: the area of each layer (and of base + tail)
constexpr double kUnit = 0x1p-53;

double density(double x) {
  return std::exp(-0.5 * x * x);  // unnormalised N(0, 1)
}

/// The ziggurat's layers (Doornik 2005): right edges x[i] (x[0] = v / f(r), the base layer's width with its
/// tail; x[1] = r; x[256] = 0), the density's heights there, and the ratios x[i+1] / x[i] below which a
/// draw is inside the next layer.
struct Layers {
  std::array<double, kLayers + 1> edge{};
  std::array<double, kLayers + 1> height{};  // f(x[i])
  std::array<double, kLayers> inner_ratio{};
  Layers() {
    double f = density(kTailStart);
    edge[0] = kLayerArea / f;
    edge[1] = kTailStart;
    edge[kLayers] = 0.0;
    for (int i = 2; i < kLayers; ++i) {
      edge[i] = std::sqrt(-2.0 * std::log(kLayerArea / edge[i - 1] + f));
      f = density(edge[i]);
    }
    for (int i = 0; i <= kLayers; ++i)
      height[i] = density(edge[i]);
    for (int i = 0; i < kLayers; ++i)
      inner_ratio[i] = edge[i + 1] / edge[i];
  }
};

const Layers& layers() {
  static const Layers table;
  return table;
}

double uniform_of(std::uint64_t bits) {
  return static_cast<double>(static_cast<std::int64_t>(bits >> 11)) * kUnit;  // < 2^53: a signed convert
}

/// A normal draw's first 64 bits: its layer (the low 8 bits) and a uniform in [-1, 1) (the top 53).
struct FirstBits {
  int layer;
  double u;
  explicit FirstBits(std::uint64_t bits)
      : layer(static_cast<int>(bits & (kLayers - 1))), u(2.0 * uniform_of(bits) - 1.0) {}
  bool inside(const Layers& table) const { return std::abs(u) < table.inner_ratio[layer]; }
  double value(const Layers& table) const { return u * table.edge[layer]; }
};

/// The rest of a normal draw whose first bits fell outside their layer's rectangle: the tail beyond r (layer
/// 0), or the wedge between the rectangle and the density; a rejected draw starts again.
double standard_normal_outside(Rng& rng, const Layers& table, FirstBits first) {
  for (;;) {
    if (first.layer == 0) {  // the tail (Marsaglia 1964): exponential proposals, accepted by a second
      double x = 0.0, y = 0.0;
      do {
        x = std::log(1.0 - uniform_of(rng())) / kTailStart;  // 1 - U in (0, 1]: finite logs
        y = std::log(1.0 - uniform_of(rng()));
      } while (-2.0 * y < x * x);
      return first.u < 0.0 ? x - kTailStart : kTailStart - x;
    }
    // The wedge: accepted when a uniform height between the layer's two edges' is under the density.
    const double x = first.value(table);
    const double outer = table.height[first.layer], inner = table.height[first.layer + 1];  // outer < inner
    if (outer + uniform_of(rng()) * (inner - outer) < density(x))
      return x;
    first = FirstBits(rng());
    if (first.inside(table))
      return first.value(table);
  }
}

/// out[j] = draw(engine j mod 2, j) for j < count, the two engines' steps overlapping.
template <class Draw>
void fill_interleaved(std::array<Rng, 2>& engines, double* out, std::ptrdiff_t count, Draw draw) {
  // Local copies, named: behind the member, the compiler reloads and stores each 128-bit state around every
  // store to `out` (fill_with_draws.hpp). Two engines' states and increments fill 8 registers; four would
  // spill them to the stack, which costs more than the overlap gains.
  Rng even = engines[0], odd = engines[1];
  std::ptrdiff_t j = 0;
  for (; j + 2 <= count; j += 2) {
    out[j] = draw(even, j);
    out[j + 1] = draw(odd, j + 1);
  }
  if (j < count)
    out[j] = draw(even, j);
  engines = {even, odd};
}

}  // namespace

BlockDraws::BlockDraws(std::uint64_t seed, std::uint64_t first_stream)
    : engines_{make_stream(seed, first_stream), make_stream(seed, first_stream + 1)} {}

void BlockDraws::fill_uniform(double* out, std::ptrdiff_t count) {
  fill_interleaved(engines_, out, count, [](Rng& rng, std::ptrdiff_t) { return uniform_of(rng()); });
}

void BlockDraws::fill_standard_normal(double* out, std::ptrdiff_t count) {
  const Layers& table = layers();
  // Two passes, so that the first, which decides almost every draw, calls nothing and keeps the engines in
  // registers: it accepts the draws inside their layer's rectangle and lists the others, which the second
  // pass completes in order, each from its own engine.
  outside_.resize(static_cast<std::size_t>(std::max<std::ptrdiff_t>(count, 0)));
  std::pair<std::ptrdiff_t, std::uint64_t>* const outside = outside_.data();
  const double* const ratio = table.inner_ratio.data();
  const double* const edge = table.edge.data();
  std::size_t outside_count = 0;
  fill_interleaved(engines_, out, count, [&](Rng& rng, std::ptrdiff_t j) {
    const std::uint64_t bits = rng();
    const FirstBits first(bits);
    outside[outside_count] = {j, bits};
    outside_count += std::abs(first.u) < ratio[first.layer] ? 0 : 1;
    return first.u * edge[first.layer];
  });
  for (std::size_t i = 0; i < outside_count; ++i) {
    const auto [j, bits] = outside_[i];
    out[j] = standard_normal_outside(engines_[static_cast<std::size_t>(j % 2)], table, FirstBits(bits));
  }
}

}  // namespace acda::uq
