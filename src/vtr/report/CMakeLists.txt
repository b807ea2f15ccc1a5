# Figures and report pages (PNG via Cairo, HTML): the only module that draws, so the
# libraries navigation and localization link stay free of Cairo.
vtr_add_module(report DEPS vtr::map vtr::eval vtr::plot vtr::serialize PkgConfig::CAIRO)
