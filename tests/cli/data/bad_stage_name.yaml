stages:
  - name: ../x
    epochs: 1
