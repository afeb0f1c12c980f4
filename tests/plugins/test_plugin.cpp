// The test stages as a loadable plugin, for the CLI tests.
#include "../support/test_stages.hpp"

VP_PLUGIN("test", "0.1.0", "Stages for vpipe's own tests", registrar) { vp::test::register_test_stages(registrar); }
