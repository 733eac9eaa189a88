# Stateless workers: scale with `kubectl scale deployment bipedevo-worker --replicas N`. Each
# uses all the CPUs it requests (--threads); they reconnect by themselves if the master restarts.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: bipedevo-worker
  labels: {app.kubernetes.io/name: bipedevo, app.kubernetes.io/component: worker}
spec:
  replicas: 4
  selector:
    matchLabels: {app.kubernetes.io/name: bipedevo, app.kubernetes.io/component: worker}
  template:
    metadata:
      labels: {app.kubernetes.io/name: bipedevo, app.kubernetes.io/component: worker}
    spec:
      containers:
        - name: worker
          image: bipedevo:0.1.0
          args: ["--connect", "tcp://bipedevo-master:5555", "--threads", "2"]
          resources:
            requests: {cpu: "2", memory: 64Mi}
            limits: {cpu: "2", memory: 256Mi}
