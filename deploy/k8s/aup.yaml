# aup on Kubernetes: the same image and roles as deploy/docker-compose.yml. NOT TESTED: no
# Kubernetes cluster was reachable where this was written; the compose cluster is what
# deploy/drill checks. See README.md, "Cluster (docker compose)", for the limits.
#
# Before applying (namespace `aup`):
#   kubectl create namespace aup
#   kubectl -n aup create secret generic aup-token --from-file=token=deploy/.secrets/token
#   kubectl -n aup create configmap aup-run --from-file=run.toml=deploy/run.toml
#   # the image on every node (no registry here): e.g. `kind load docker-image aup-cluster:dev`
#   # or `docker save aup-cluster:dev | ssh NODE sudo k3s ctr images import -`
#   kubectl -n aup apply -f deploy/k8s/aup.yaml
#
# Shape: one Job pod runs the coordinator and the learner side by side (they share the run
# directory on one ReadWriteOnce volume); an Indexed Job runs the actors, the completion index
# being the actor slot (parallelism = completions = actors.count = AUP_ACTORS below). Jobs, not
# Deployments: every role exits 0 when the run is over and must then stay down. A container
# that fails is restarted in place (restartPolicy OnFailure): the coordinator resumes its run
# (aup-entry adds --resume), the learner its newest checkpoint (--resume), an actor its slot.
---
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: aup-runs
spec:
  accessModes: [ReadWriteOnce]
  resources:
    requests:
      storage: 5Gi
---
apiVersion: v1
kind: Service
metadata:
  name: aup-coordinator
spec:
  # The trainer pod is not Ready while its learner restarts; actors still reach the coordinator.
  publishNotReadyAddresses: true
  selector:
    app.kubernetes.io/name: aup
    app.kubernetes.io/component: trainer
  ports:
    - name: grpc
      port: 50051
      targetPort: 50051
    # Prometheus's /metrics (scrape aup-coordinator:9090).
    - name: metrics
      port: 9090
      targetPort: 9090
---
apiVersion: v1
kind: Service
metadata:
  name: aup-learner
spec:
  publishNotReadyAddresses: true
  selector:
    app.kubernetes.io/name: aup
    app.kubernetes.io/component: trainer
  ports:
    - name: grpc
      port: 50052
      targetPort: 50052
---
apiVersion: batch/v1
kind: Job
metadata:
  name: aup-trainer
spec:
  backoffLimit: 20
  template:
    metadata:
      labels:
        app.kubernetes.io/name: aup
        app.kubernetes.io/component: trainer
    spec:
      restartPolicy: OnFailure
      securityContext:
        runAsUser: 65534
        runAsGroup: 65534
        fsGroup: 65534
      volumes:
        - name: runs
          persistentVolumeClaim:
            claimName: aup-runs
        - name: token
          secret:
            secretName: aup-token
            defaultMode: 0444
            items:
              - key: token
                path: aup_token
        - name: run-config
          configMap:
            name: aup-run
      containers:
        - name: coordinator
          image: aup-cluster:dev
          imagePullPolicy: IfNotPresent
          command: ["/aup-entry"]
          args: ["coordinator", "--config", "/etc/aup/run.toml", "--actors", "2"]
          env:
            - { name: AUP_RUN_DIR, value: /runs/run }
            - { name: AUP_LISTEN, value: "0.0.0.0:50051" }
            - { name: AUP_TOKEN_FILE, value: /run/secrets/aup_token }
            - { name: AUP_METRICS_LISTEN, value: "0.0.0.0:9090" }
          ports:
            - containerPort: 50051
            - { name: metrics, containerPort: 9090 }
          volumeMounts:
            - { name: runs, mountPath: /runs }
            - { name: token, mountPath: /run/secrets, readOnly: true }
            - { name: run-config, mountPath: /etc/aup, readOnly: true }
          # The kubelet's own gRPC probe: health needs no token (it reveals only SERVING).
          readinessProbe:
            grpc:
              port: 50051
              service: aup.v1.Coordinator
            periodSeconds: 5
            timeoutSeconds: 8
        - name: learner
          image: aup-cluster:dev
          imagePullPolicy: IfNotPresent
          args: ["learner", "--resume"]
          env:
            - { name: AUP_COORDINATOR, value: "127.0.0.1:50051" }
            - { name: AUP_LISTEN, value: "0.0.0.0:50052" }
            - { name: AUP_ADVERTISE, value: "aup-learner:50052" }
            - { name: AUP_TOKEN_FILE, value: /run/secrets/aup_token }
          ports:
            - containerPort: 50052
          volumeMounts:
            - { name: runs, mountPath: /runs }
            - { name: token, mountPath: /run/secrets, readOnly: true }
          readinessProbe:
            grpc:
              port: 50052
              service: aup.v1.Learner
            periodSeconds: 5
            timeoutSeconds: 8
      terminationGracePeriodSeconds: 60
---
apiVersion: batch/v1
kind: Job
metadata:
  name: aup-actors
spec:
  completionMode: Indexed
  completions: 2     # = actors.count (--actors above)
  parallelism: 2
  backoffLimit: 50
  template:
    metadata:
      labels:
        app.kubernetes.io/name: aup
        app.kubernetes.io/component: actor
    spec:
      restartPolicy: OnFailure
      securityContext:
        runAsUser: 65534
        runAsGroup: 65534
      volumes:
        - name: token
          secret:
            secretName: aup-token
            defaultMode: 0444
            items:
              - key: token
                path: aup_token
      containers:
        - name: actor
          image: aup-cluster:dev
          imagePullPolicy: IfNotPresent
          # aup-entry: the slot comes from AUP_SLOT (the completion index), and an actor that a
          # stopping learner told `finished` is started again while the run goes on.
          command: ["/aup-entry"]
          args: ["actor"]
          env:
            - { name: AUP_COORDINATOR, value: "aup-coordinator:50051" }
            - { name: AUP_TOKEN_FILE, value: /run/secrets/aup_token }
            - name: AUP_SLOT
              valueFrom:
                fieldRef:
                  fieldPath: metadata.annotations['batch.kubernetes.io/job-completion-index']
          volumeMounts:
            - { name: token, mountPath: /run/secrets, readOnly: true }
          resources:
            requests:
              cpu: "1"
      terminationGracePeriodSeconds: 30
