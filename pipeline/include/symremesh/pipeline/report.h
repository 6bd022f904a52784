// JSON forms of the reports that the CLI prints and writes (docs/user-guide.md lists the fields).
#pragma once

#include "symremesh/core/progress.h"
#include "symremesh/pipeline/evaluate.h"
#include "symremesh/pipeline/repair.h"

#include <nlohmann/json.hpp>

namespace symremesh {

nlohmann::json toJson(const RepairReport& report);
nlohmann::json toJson(const MeshStats& stats);
nlohmann::json toJson(const EvaluateResult& result);
nlohmann::json toJson(const std::vector<StageTiming>& timings);

// A short deterministic colour for an id (proxy maps): well-spread hues, never black.
std::array<std::uint8_t, 3> idColor(int id);

}  // namespace symremesh
