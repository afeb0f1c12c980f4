#pragma once
// The identity of a run (RunOptions::identity): the pipeline's name, each node's type, the value of
// every parameter of the source and the stages (defaults included; files and folders by their
// absolute paths), how each input is wired, and the version of each plugin the run uses, as
// `key<TAB>value` lines.
#include <string>

#include "pipeline/plan.hpp"

namespace vp::engine {

std::string run_identity(const Plan& plan, const Registry& registry);

}  // namespace vp::engine
