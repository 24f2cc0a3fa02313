#pragma once
// Fragment masses per broken shell as fractions of that shell's own mass: the footing on which
// `shellfrag match` compares eggs with model runs (each egg or image by its own total, each run
// by M_tot), with the smallest fraction each shell resolves.
#include <span>
#include <string>
#include <vector>

#include "shellfrag/compare/mass_sample.hpp"
#include "shellfrag/imaging/experiment_file.hpp"

namespace shellfrag::match {

struct ShellFractions {
  std::vector<double> fractions;  // m_i / M_shell, each in (0, 1]
  double resolution = 0.0;        // smallest resolved fraction: dust cut-off or one node's mass over M_shell
};

// A sample of one shell: masses / total_mass; resolution = resolution_limit / total_mass, or
// the smallest mass's fraction when the sample states no limit. InputError (naming `where`)
// without a total mass.
ShellFractions shell_fractions(const MassSample& sample, const std::string& where);

// The experiment's shells: one per scanned image (its pixel masses over its total_px, the
// experiment's dust cut-off over the same), or one for a plain mass sample. InputError naming
// `path` when no shell holds a fragment, an image states no total, or the lab's egg count
// differs from the number of images (which images make one egg is not recorded).
std::vector<ShellFractions> experiment_shells(const imaging::ExperimentRecord& experiment, const std::string& path);

// The cut-off both sides resolve: the largest resolution of all shells.
double common_cut(std::span<const ShellFractions> a, std::span<const ShellFractions> b);

}  // namespace shellfrag::match
