name: ci
on: [push, pull_request]
jobs:
  test:
    runs-on: ubuntu-latest
    container: debian:12
    timeout-minutes: 90
    steps:
      - run: apt-get update && apt-get install -y git make ca-certificates
      - uses: actions/checkout@v4
      # Vite 8 wants Node 20.19 or newer; Debian 12's own nodejs is 18.
      - uses: actions/setup-node@v4
        with:
          node-version: 20
      # Without ../shared beside the clone, setup downloads the clips and checks their sha256.
      - run: bash .ci/run
