#pragma once
// The discs of the absorbing sides of a workpiece (Lysmer and Kuhlemeyer's viscous boundary,
// with a spring for static support): each carries a dashpot matrix Z and a spring matrix K to its
// rest position, both already multiplied by the disc's share of the side's area, so the force
// on it is -(Z v + K (x - x_rest)). Ascending by disc, one entry per disc (a corner disc holds
// the sum of its two sides).
#include <cstdint>
#include <vector>

namespace chipdem {

// A symmetric 2 x 2 matrix.
struct Sym2 {
  double xx = 0, xy = 0, yy = 0;
};

struct BoundaryAnchors {
  std::vector<std::int32_t> disc;
  std::vector<double> rest_x, rest_y;  // m
  std::vector<Sym2> dashpot;           // N s/m
  std::vector<Sym2> spring;            // N/m
  std::vector<double> absorbed;        // J, dissipated by each disc's dashpot since t = 0

  std::size_t size() const { return disc.size(); }
  bool empty() const { return disc.empty(); }
  // Adds Z and K to disc i's entry (created at its rest position if new), keeping the order.
  void add(std::int32_t i, double x, double y, const Sym2& z, const Sym2& k);
};

}  // namespace chipdem
