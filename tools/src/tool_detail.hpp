// Internals shared by the tools/ sources (not installed).
#pragma once

#include <sinew/models/storage.hpp>
#include <sinew/tools/run_tool.hpp>

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace sinew::tools::detail {

/// Writes `tables` (name -> table) into a temporary sibling of `dir`, then renames
/// each into `dir` (which may hold other files, as OpenSim's results folders do).
/// Returns the names written. Throws models::WriteError; no temporary is left.
std::vector<std::string> writeTables(const std::string& dir,
                                     const std::vector<std::pair<std::string, models::Storage>>& tables);

/// ForwardTool (forward_tool.cpp).
RunToolResult runForwardTool(const ToolSetup& s, const std::string& dir,
                             const std::function<void(const std::string&)>& note);

}  // namespace sinew::tools::detail
