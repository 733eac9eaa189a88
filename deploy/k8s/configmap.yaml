# Run parameters: a bipedevo-master --config file (TOML/INI, key = flag name without "--").
apiVersion: v1
kind: ConfigMap
metadata:
  name: bipedevo-run
  labels: {app.kubernetes.io/name: bipedevo}
data:
  run.toml: |
    controller = "decoupled"
    seed = 1
    population = 200
    generations = 300
    steps = 2000
