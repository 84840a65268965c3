# A starts global and partly converges: at its first detection of B its belief holds two or more
# modes (cmcl scenario generate --observer global --min-modes 2). Env3's four look-alike rooms,
# and twins.yaml, a hall that looks the same turned by 180 degrees. Each folder's index.yaml has
# the command that made it.
scenarios:
  - env3/multimodal_env3_00.yaml
  - env3/multimodal_env3_01.yaml
  - env3/multimodal_env3_02.yaml
  - env3/multimodal_env3_03.yaml
  - env3/multimodal_env3_04.yaml
  - env3/multimodal_env3_05.yaml
  - env3/multimodal_env3_06.yaml
  - env3/multimodal_env3_07.yaml
  - twins/multimodal_twins_00.yaml
  - twins/multimodal_twins_01.yaml
  - twins/multimodal_twins_02.yaml
  - twins/multimodal_twins_03.yaml
  - twins/multimodal_twins_04.yaml
  - twins/multimodal_twins_05.yaml
  - twins/multimodal_twins_06.yaml
  - twins/multimodal_twins_07.yaml
