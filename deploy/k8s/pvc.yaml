# Results and checkpoints survive the master pod: a restarted master resumes from here.
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: bipedevo-results
  labels: {app.kubernetes.io/name: bipedevo}
spec:
  accessModes: [ReadWriteOnce]
  resources:
    requests:
      storage: 1Gi
