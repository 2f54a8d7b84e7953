# Joins the 40 shard files of table-build-job.yaml into one table (byte-identical to a single
# `table build` of the same grid) on the shared volume: /shards/lookup_table_large.yaml.
# Apply it after the build Job completed (`kubectl wait`, see table-build-job.yaml); the init
# container also waits until all shard files are there, so applying both at once works too.
apiVersion: batch/v1
kind: Job
metadata:
  name: wheel-reconfig-table-merge
spec:
  completions: 1
  backoffLimit: 2
  template:
    spec:
      restartPolicy: Never
      initContainers:
        - name: wait-for-shards
          image: wheel-reconfig:latest
          imagePullPolicy: IfNotPresent
          env:
            - name: SHARDS
              value: "40"
          command: ["/bin/sh", "-c"]
          args:
            - >-
              set -eu;
              K=1;
              while [ "$K" -le "$SHARDS" ]; do
              while [ ! -s "/shards/shard-$K-of-$SHARDS.yaml" ]; do sleep 10; done;
              K=$((K + 1));
              done
          volumeMounts:
            - name: shards
              mountPath: /shards
      containers:
        - name: merge
          image: wheel-reconfig:latest
          imagePullPolicy: IfNotPresent
          command: ["/bin/sh", "-c"]
          args:
            - >-
              set -eu;
              wheel-reconfig table merge --json
              --out /shards/lookup_table_large.yaml
              /shards/shard-*-of-40.yaml
          resources:
            requests:
              cpu: "1"
              memory: 512Mi
          volumeMounts:
            - name: shards
              mountPath: /shards
      volumes:
        - name: shards
          persistentVolumeClaim:
            claimName: wheel-reconfig-tables
