name: huge
period: 1e-300
duration: 1e9
actors:
  - name: arm
    model: ../robots/tiny.yaml
    tracker: {max_window: 1e300}
    noise: {seed: 1e30}
