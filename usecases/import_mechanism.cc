#include "usecases/import_mechanism.h"

#include <filesystem>
#include <utility>

#include "core/common/error.h"
#include "core/io/axle_sweep_table.h"
#include "core/io/mechanism_file.h"
#include "core/io/output_file.h"
#include "core/kinematics/axle_mechanism.h"
#include "core/kinematics/mechanism.h"

namespace suspopt {

std::vector<std::string> ImportOutcome::paths() const {
  std::vector<std::string> list;
  for (const ImportedFile& file : files) list.push_back(file.path);
  return list;
}

ImportOutcome ConvertSuspensionExplorer(const ImportRequest& request) {
  SuspensionExplorerImport imported =
      LoadSuspensionExplorer(request.geometry, request.sweep, request.options);
  ImportOutcome outcome{.mechanism = request.out,
                        .sweep_positions = imported.axle_sweep.size(),
                        .axle = imported.is_axle(),
                        .notes = imported.notes};
  if (imported.right) {
    outcome.right_file = TaggedPath(request.out, "right");
    imported.corner.axle->right_file =
        std::filesystem::path(*outcome.right_file).filename().string();
  }
  try {
    if (imported.is_axle()) {
      AxleMechanism(imported.corner, imported.right);
    } else {
      Mechanism{imported.corner};
    }
  } catch (const InputError& e) {
    const std::string key = e.key().empty() ? "" : e.key() + ": ";
    throw InputError(request.geometry + ": as a suspopt mechanism: " + key + e.what(), e.key());
  }
  const std::string comment = "imported from " + request.geometry +
                              " by suspopt import suspension-explorer (docs/import.md)";
  if (imported.right) {
    outcome.files.push_back({*outcome.right_file, MechanismFileText(*imported.right, comment)});
  }
  if (!imported.axle_sweep.empty()) {
    outcome.sweep_table =
        std::filesystem::path(request.out).replace_extension(".sweep.csv").string();
    outcome.files.push_back({*outcome.sweep_table, AxleSweepTableText(imported.axle_sweep)});
  }
  outcome.files.push_back({request.out, MechanismFileText(imported.corner, comment)});
  return outcome;
}

void WriteImport(const ImportOutcome& outcome) {
  OutputBatch batch;
  for (const ImportedFile& file : outcome.files) batch.Write(file.path, file.text);
  batch.Commit();
}

}  // namespace suspopt
