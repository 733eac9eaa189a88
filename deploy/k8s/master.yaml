# The master: a Job (restarted on failure; it resumes from the checkpoint on the volume) and a
# Service giving workers and status clients a stable name for its two endpoints.
apiVersion: batch/v1
kind: Job
metadata:
  name: bipedevo-master
  labels: {app.kubernetes.io/name: bipedevo, app.kubernetes.io/component: master}
spec:
  backoffLimit: 10
  template:
    metadata:
      labels: {app.kubernetes.io/name: bipedevo, app.kubernetes.io/component: master}
    spec:
      restartPolicy: OnFailure
      terminationGracePeriodSeconds: 30
      containers:
        - name: master
          image: bipedevo:0.1.0
          command: ["/bin/sh", "-c"]
          # Resume when the volume already holds this run's checkpoint.
          args:
            - >-
              if [ -f /results/run/checkpoint.json ]; then
              exec bipedevo-master --resume /results/run --bind tcp://*:5555 --status-bind tcp://*:5556;
              else exec bipedevo-master --config /config/run.toml --out /results/run
              --bind tcp://*:5555 --status-bind tcp://*:5556; fi
          ports:
            - {name: workers, containerPort: 5555}
            - {name: status, containerPort: 5556}
          resources:
            requests: {cpu: 500m, memory: 256Mi}
            limits: {memory: 1Gi}
          volumeMounts:
            - {name: results, mountPath: /results}
            - {name: config, mountPath: /config, readOnly: true}
      volumes:
        - name: results
          persistentVolumeClaim: {claimName: bipedevo-results}
        - name: config
          configMap: {name: bipedevo-run}
---
apiVersion: v1
kind: Service
metadata:
  name: bipedevo-master
  labels: {app.kubernetes.io/name: bipedevo}
spec:
  selector: {app.kubernetes.io/name: bipedevo, app.kubernetes.io/component: master}
  ports:
    - {name: workers, port: 5555, targetPort: workers}
    - {name: status, port: 5556, targetPort: status}
