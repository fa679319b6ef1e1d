# Fig. 2c (a conical aster surface) as a YAML options file: the same options as
# options/fig2c.opts, read with
#   nemamorph solve -options_file_yaml examples/fig2c.yaml
# Each key is an option without its dash. A mapping nests a prefix: the keys under
# "tao:" are -tao_<key> (tao: {type: bnls} is -tao_type bnls). Values are strings to
# PETSc, as on the command line. Source of the values: options/fig2c.opts (SI
# Section 5, row "Fig. 2c"); tests/cli/yaml_options.py checks that both files give the
# same answer.
kB: 0.1
sigma: 0.1
k1: 0.5
k2: 0.1
k3: 0.4
core_radius: 0.01
bc_slope: free
bc_phase: free
phase_mode: field
