name: paper
scenarios:
  - ../configs/scenarios/standard.yaml
  - ../configs/scenarios/single_top.yaml
  - ../configs/scenarios/single_bottom.yaml
  - ../configs/scenarios/double_top.yaml
  - ../configs/scenarios/double_bottom.yaml
  - ../configs/scenarios/double_top_cd2.65.yaml
  - ../configs/scenarios/double_top_cd4.5.yaml
  - ../configs/scenarios/double_bottom_cd2.65.yaml
  - ../configs/scenarios/double_bottom_cd4.5.yaml
stages:
  - lut
  - orbit
  - noise
  - gfr
  - report
overrides: {}
gfr_ranks: all
slurm:
  partition: ""
  account: ""
  prepare:
    time: 01:00:00
    mem: 4G
    cpus: 1
    ntasks: 1
  gfr:
    time: 04:00:00
    mem: 16G
    cpus: 1
    ntasks: 8
  report:
    time: 00:30:00
    mem: 4G
    cpus: 1
    ntasks: 1