#pragma once
// The reference FDCM demo's parameters (../shared/data/PROVENANCE.md) as pipelines/fdcm_demo.yaml
// spells them, for the tests and benchmarks that run the matcher without the pipeline (keep the
// three in step).
#include "field.hpp"
#include "fit_lines.hpp"
#include "match.hpp"

namespace vp::test {

inline const fdcm::FieldSettings kDemoField{60, 30.0, 0.5};
inline const lines::FitSettings kDemoQueryFit{2.0, 2.0, 0.75};

inline fdcm::SearchSettings demo_search() {
  fdcm::SearchSettings s;
  s.template_scale = 0.6761;
  s.scale_base = 1.2;
  s.scale_from = -7;
  s.scale_to = 0;
  s.aspect_base = 1.1;
  s.aspect_from = -1;
  s.aspect_to = 1;
  s.step = 2;
  s.threshold = 0.12;
  return s;
}

}  // namespace vp::test
