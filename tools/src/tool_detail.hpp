// Internals shared by the tools/ sources (not installed).
#pragma once

#include <sinew/models/storage.hpp>
#include <sinew/tools/run_tool.hpp>

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace sinew::tools::detail {

/// Writes `tables` (name -> table) into `dir` together or not at all
/// (models::StagedFiles); other files of `dir` stay, as in OpenSim's results
/// folders. Returns the names written. Throws models::WriteError.
std::vector<std::string> writeTables(const std::string& dir,
                                     const std::vector<std::pair<std::string, models::Storage>>& tables);

/// ForwardTool (forward_tool.cpp).
RunToolResult runForwardTool(const ToolSetup& s, const std::string& dir,
                             const std::function<void(const std::string&)>& note);

}  // namespace sinew::tools::detail
