#include "assembly_state_payload.hpp"
#include "stages.hpp"

VP_PLUGIN("assembly", "0.1.0",
          "Assemblies: the parts' contact graph, its valid (connected) states, and the state multi-view evidence shows",
          registrar) {
  registrar.type<vp::assembly::AssemblyState>();
  vp::assembly::register_state(registrar);
  vp::assembly::register_draw(registrar);
}
