# the pages' shared parts: gnuplot's SVGs and the HTML helpers
lander_add_test(page_test LABEL page
  SOURCES gnuplot_test.cc html_test.cc
  DEPS lander::page)
