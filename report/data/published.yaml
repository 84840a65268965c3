# Figures published elsewhere that the reports print beside the measured ones: the paper's
# (Zimmerman, Giusti and Guzzi, IROS 2024) and the project's own micro-benchmarks. Compiled into
# cmcl (report/src/published.cpp); docs/results.md and docs/benchmarks.md cite this file.
format: cmcl-published
version: 1

# Table III: success rate of the delocalized robot, %, and the mean convergence time, s (null
# where the paper gives none), per environment; env3_real is its Env3 (real) column.
table_iii:
  mcl:        {env1: [17.8, 11.2], env2: [16.7, 7.8],  env3: [0.0, null],   env3_real: [0.0, null]}
  thinning:   {env1: [51.1, 32.4], env2: [90.0, 24.5], env3: [100.0, 45.6], env3_real: [70.6, 43.8]}
  naive:      {env1: [51.1, 29.7], env2: [90.0, 24.6], env3: [90.0, 53.1],  env3_real: [76.5, 38.2]}
  fox:        {env1: [46.7, 34.8], env2: [76.7, 17.4], env3: [10.0, 91.1],  env3_real: [5.9, 39.5]}
  prorok:     {env1: [40.0, 43.3], env2: [93.3, 18.3], env3: [95.0, 41.0],  env3_real: [17.6, 27.5]}
  kmeans:     {env1: [33.3, 51.9], env2: [70.0, 16.5], env3: [0.0, null],   env3_real: [5.9, 39.9]}
  compresspp: {env1: [60.0, 34.2], env2: [100.0, 23.1], env3: [100.0, 47.9], env3_real: [88.2, 41.2]}

# Sec. VI-B: bytes per message for 10000 particles, and the words the paper gives them in.
bytes_per_message:
  naive:      [120000, "120 kB"]
  fox:        [1000, "about 1 kB"]
  prorok:     [256, "256 B"]
  kmeans:     [192, "192 B"]
  compresspp: [512, "512 B"]

# Table IV: compression on the sender and fusion on the receiver, ms, 10000 particles, on the
# authors' laptop (i9).
table_iv:
  thinning:   [0.1, 2.6]
  naive:      [0.1, 286.1]
  fox:        [5.4, 0.4]
  prorok:     [20.8, 1.0]
  kmeans:     [1.6, 1.5]
  compresspp: [32.2, 2.5]

# bench/exchange_bench at the methods' defaults, 10000 particles, on the project's 2-core
# machine: compression and fusion, ms (docs/benchmarks.md, "Exchange methods").
micro_benchmarks:
  thinning:   [0.21, 0.53]
  naive:      [2.5, 45.1]
  fox:        [0.76, 0.21]
  prorok:     [0.74, 0.58]
  kmeans:     [0.34, 0.21]
  compresspp: [4.5, 0.53]
  gmm:        [2.6, 0.16]
