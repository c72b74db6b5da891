name: ci
on: [push, pull_request]
jobs:
  test:
    runs-on: ubuntu-latest
    container: debian:12
    timeout-minutes: 90
    steps:
      - run: apt-get update && apt-get install -y git make nodejs npm ca-certificates
      - uses: actions/checkout@v4
      # Without ../shared beside the clone, setup downloads the clips and checks their sha256.
      - run: bash .ci/run
