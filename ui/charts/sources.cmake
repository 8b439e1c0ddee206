# Live chart sources (relative to ui/).
set(HEXAMILL_UI_CHARTS_SOURCES
    charts/chartspanel.cpp charts/chartspanel.h charts/charts_panel_private.h
    charts/chart_metrics.cpp
    charts/chart_plot_tab.cpp
    charts/chart_toolbar.cpp
    charts/samplehistory.cpp charts/samplehistory.h
    charts/qcustomplot_include.h
)
