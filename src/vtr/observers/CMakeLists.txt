# Observers of the runtime: metrics against ground truth, per-frame logs, progress lines.
vtr_add_module(observers DEPS vtr::runtime vtr::eval vtr::io)
