name: nightly
on:
  schedule:
    - cron: "0 2 * * *"
  workflow_dispatch: {}
jobs:
  matrix:
    runs-on: ubuntu-latest
    container: debian:12
    timeout-minutes: 180
    steps:
      - run: apt-get update && apt-get install -y git
      - uses: actions/checkout@v4
      # The fetched datasets, kept between nights; a new catalogue (other URLs or checksums)
      # starts a new cache.
      - name: Dataset cache
        uses: actions/cache@v4
        with:
          path: ~/.cache/slam-bench
          key: datasets-${{ hashFiles('datasets/catalog.yaml', 'configs/nightly.yaml') }}
          restore-keys: datasets-
      # The results database, kept between nights: the history, the gate's noise and the reused
      # reference runs come from it (docs/history.md). A new key every night, restored from the
      # latest: each night adds to the database it found.
      - name: Results database
        uses: actions/cache@v4
        with:
          path: results/db
          key: bench-db-${{ github.run_id }}
          restore-keys: bench-db-
      - name: Full matrix and regression gate
        run: scripts/nightly.sh
      - name: Tables and figures
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: nightly-results
          path: |
            results/nightly/summary.*
            results/nightly/tables.md
            results/nightly/report.*
            results/nightly/gate.md
            results/nightly/history.*
            results/nightly/bisect.txt
            results/nightly/mutations.txt
            results/nightly/figures/
            results/nightly/manifest.json
