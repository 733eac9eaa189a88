// MAP-Elites' archive: a grid over gait descriptors, each cell holding the fittest genome found
// whose walk falls in it.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "common/sim/evaluation.h"
#include "master/map_elites_config.h"

namespace bipedevo {

struct Elite {
  std::uint64_t id = 0;  // the genome's id in the run
  std::vector<double> genes;
  EvaluationResult result;  // with its descriptors
};

class GridArchive {
 public:
  explicit GridArchive(ArchiveShape shape) : shape_(std::move(shape)) {}

  // The cell of a walk's descriptors (each clipped into its range), or none when the walk does
  // not define one of the archive's descriptors.
  [[nodiscard]] std::optional<std::size_t> cell_of(const GaitDescriptors& descriptors) const;
  // Each descriptor's cell index of CELL, in the shape's order.
  [[nodiscard]] std::vector<int> coordinates(std::size_t cell) const;
  // Puts ELITE in its cell if the cell is empty or ELITE is fitter than its elite (a tie keeps
  // the elite: the earlier genome). Returns whether it went in. ELITE's result must carry
  // descriptors.
  bool insert(const Elite& elite);

  [[nodiscard]] const ArchiveShape& shape() const { return shape_; }
  [[nodiscard]] const std::map<std::size_t, Elite>& elites() const { return elites_; }
  // Share of the cells holding an elite.
  [[nodiscard]] double coverage() const;
  // The sum over the elites of their fitness above 0 (a walk backwards adds nothing).
  [[nodiscard]] double qd_score() const;
  // The fittest elite (the lowest cell on a tie), or none when the archive is empty.
  [[nodiscard]] const Elite* best() const;

  // The elites as the checkpoint and archive.json hold them (cell, coordinates, id, fitness,
  // steps, stop, descriptors by name, genes), and back: from_json throws std::invalid_argument
  // naming what does not fit the shape.
  [[nodiscard]] nlohmann::json to_json() const;
  static GridArchive from_json(ArchiveShape shape, const nlohmann::json& elites);

 private:
  ArchiveShape shape_;
  std::map<std::size_t, Elite> elites_;
};

}  // namespace bipedevo
