# Only the required keys: every default applies
format: cmcl-scenario
version: 1
environment: env3
seed: 0
duration_s: 60
robots:
  - name: solo
    start: [7, 7, 0]
    goals: [[6, 7.5]]
