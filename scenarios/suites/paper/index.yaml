# The paper's 19 simulated runs (Sec. V-E): 9 in Env1, 6 in Env2, 4 in Env3.
# Regenerate with the commands in each folder's index.yaml.
scenarios:
  - env1/env1_00.yaml
  - env1/env1_01.yaml
  - env1/env1_02.yaml
  - env1/env1_03.yaml
  - env1/env1_04.yaml
  - env1/env1_05.yaml
  - env1/env1_06.yaml
  - env1/env1_07.yaml
  - env1/env1_08.yaml
  - env2/env2_00.yaml
  - env2/env2_01.yaml
  - env2/env2_02.yaml
  - env2/env2_03.yaml
  - env2/env2_04.yaml
  - env2/env2_05.yaml
  - env3/env3_00.yaml
  - env3/env3_01.yaml
  - env3/env3_02.yaml
  - env3/env3_03.yaml
