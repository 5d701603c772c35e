# scenario files: YAML into the options of every component, with FILE:LINE:COLUMN diagnostics,
# --set overrides and the Monte Carlo randomize: section
lander_add_module(scenario
  SOURCES
    as_run.cc
    convert.cc
    loader.cc
    randomize.cc
    scenario.cc
    schema.cc
    schema_docs.cc
    schema_keys.cc
    set_override.cc
    structure_target.cc
    yaml_tree.cc
  DEPS lander::sim lander::render lander::worlds lander::onboard lander::perception
       yaml-cpp Eigen3::Eigen)
