# SVG charts of the HTML reports (no Simbody).
sinew_add_test(NAME svg_chart_test SOURCES svg_chart_test.cpp LIBS sinew_report)
