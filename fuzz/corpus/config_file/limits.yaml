extractor: {orb: {edge_threshold: 100000, patch_size: 31}, grid: {cols: 256, rows: 256, fill_per_cell: 1}}
