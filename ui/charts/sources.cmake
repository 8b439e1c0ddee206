# Live chart sources (relative to ui/).
set(HEXAMILL_UI_CHARTS_SOURCES
    charts/charts_panel.cpp charts/charts_panel.h charts/charts_panel_private.h
    charts/chart_metrics.cpp
    charts/chart_plot_tab.cpp
    charts/chart_toolbar.cpp
    charts/sample_history.cpp charts/sample_history.h
    charts/qcustomplot_include.h
)
