# The golden scenarios (tests/golden/check.sh): the bundled demo and one paper scenario of Env2.
scenarios:
  - ../../scenarios/demo.yaml
  - ../../scenarios/suites/paper/env2/env2_03.yaml
