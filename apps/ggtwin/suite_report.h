// The report of a suite's folder: each member's own page (written by `member_report`)
// and DIR/report.html over them, one row per member's controller (kinematic_error:
// per object set, controller and sigma) beside the paper's figure, linking to the
// members' pages, with the kinematic-error member's Fig. 8 plot.
#pragma once

#include <filesystem>
#include <functional>

namespace ggtwin::cli {

int write_suite_report(const std::filesystem::path& dir,
                       const std::function<int(const std::filesystem::path&)>& member_report);

}  // namespace ggtwin::cli
