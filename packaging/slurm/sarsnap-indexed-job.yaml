# One sarsnap batch as a Kubernetes Indexed Job: pod i runs shard i of N (JOB_COMPLETION_INDEX,
# with SARSNAP_SHARD_COUNT set to the same N as completions). The job list and DIR live on a
# shared volume; a failed pod is retried and skips the jobs it already finished.
#   kubectl apply -f sarsnap-indexed-job.yaml
apiVersion: batch/v1
kind: Job
metadata:
  name: sarsnap-batch
spec:
  completionMode: Indexed
  completions: 16
  parallelism: 16
  backoffLimit: 32
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: sarsnap
          image: registry.example/sarsnap:latest   # an image with sarsnap-cli installed
          command: ["sarsnap-cli", "batch", "/data/jobs.jsonl", "--out", "/data/out", "--threads", "2"]
          env:
            - name: SARSNAP_SHARD_COUNT
              value: "16"                           # = completions
          resources:
            requests: {cpu: "2", memory: 2Gi}
          volumeMounts:
            - {name: data, mountPath: /data}
      volumes:
        - name: data
          persistentVolumeClaim: {claimName: sarsnap-data}
