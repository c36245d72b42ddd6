#pragma once
// The eight cases of the paper's Table 1 (t_s and t_a ranges; RMSD at P(4, 1) over 40
// consecutive laps), with the MTBFTO the paper prints for each (eq. 6).

#include <array>

namespace protean::sim::metrics {

struct PaperCase {
  int number;
  double t_s_min_s, t_s_max_s, t_a_min_s, t_a_max_s;
  double paper_mtbfto_s;  ///< as printed in the paper (eq. 6)
};

inline constexpr std::array<PaperCase, 8> kPaperTable1{{
    {1, 2, 20, 0.3, 2.5, 10.1},
    {2, 0, 15, 0.3, 2.5, 8.6},
    {3, 0, 10, 0.3, 2.5, 6.1},
    {4, 0, 7, 0.3, 2.5, 4.6},
    {5, 2, 20, 0.3, 5, 11.35},
    {6, 0, 15, 0.3, 5, 9.85},
    {7, 0, 10, 0.3, 5, 7.35},
    {8, 0, 7, 0.3, 5, 5.85},
}};

}  // namespace protean::sim::metrics
