# Builds the look-up table of config/table_grid_large.yaml as 40 shards: a Kubernetes
# Indexed Job, pod i (JOB_COMPLETION_INDEX = 0..39) runs `table build --shard i+1/40` and
# writes its shard file to the shared volume. Then table-merge-job.yaml joins them.
#
#   kubectl apply -f deploy/k8s/table-build-job.yaml
#   kubectl wait --for=condition=complete --timeout=2h job/wheel-reconfig-table-build
#   kubectl apply -f deploy/k8s/table-merge-job.yaml
#
# The image is deploy/Dockerfile (binary + config/ + deploy/soils/, working directory at the
# repository root's layout). Change SHARDS in both Jobs and `completions` together.
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: wheel-reconfig-tables
spec:
  accessModes: [ReadWriteMany]      # every shard pod writes, the merge pod reads
  resources:
    requests:
      storage: 1Gi
---
apiVersion: batch/v1
kind: Job
metadata:
  name: wheel-reconfig-table-build
spec:
  completionMode: Indexed
  completions: 40                   # = SHARDS
  parallelism: 10
  backoffLimitPerIndex: 2           # a failed shard is retried on its own
  maxFailedIndexes: 0
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: shard
          image: wheel-reconfig:latest
          imagePullPolicy: IfNotPresent
          env:
            - name: SHARDS
              value: "40"
          command: ["/bin/sh", "-c"]
          args:
            - >-
              set -eu;
              K=$((JOB_COMPLETION_INDEX + 1));
              wheel-reconfig table build --grid config/table_grid_large.yaml
              --shard "$K/$SHARDS" --jobs 2 --json
              --out "/shards/shard-$K-of-$SHARDS.yaml"
          resources:
            requests:
              cpu: "2"
              memory: 256Mi
            limits:
              memory: 512Mi
          volumeMounts:
            - name: shards
              mountPath: /shards
      volumes:
        - name: shards
          persistentVolumeClaim:
            claimName: wheel-reconfig-tables
