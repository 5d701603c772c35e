# what the HTML pages of lander share (the episode's report.html and the batch's): the plots as
# SVG from gnuplot in one style, the style sheet, escaping and data URIs
lander_add_module(page
  SOURCES
    gnuplot.cc
    html.cc
  DEPS lander::core)
