# the base layer under every other: option validation messages, named random streams, time
# windows, did-you-mean and exact number text. depends on nothing of ours
lander_add_module(core
  SOURCES
    did_you_mean.cc
  DEPS Eigen3::Eigen)
