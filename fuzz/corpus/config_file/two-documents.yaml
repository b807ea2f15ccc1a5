vtr_config: 1
odometry: {ransac_iterations: 200}
---
odometry: {ransac_iterations: 2147483647}
