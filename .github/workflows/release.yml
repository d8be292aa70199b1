# On a version tag (v0.2.0, say): every test, then the pre-built copies a teacher needs without
# Rust — the single file and a zip of the site attached to the GitHub release — and the site
# published to GitHub Pages. `cargo xtask test` lints this file with actionlint.
name: release

on:
  push:
    tags: ["v*"]
  workflow_dispatch:

permissions:
  contents: read

concurrency:
  group: release-${{ github.ref }}
  cancel-in-progress: false

jobs:
  build:
    runs-on: ubuntu-latest
    timeout-minutes: 60
    permissions:
      contents: write
    steps:
      - uses: actions/checkout@v4
        with:
          fetch-depth: 0
      - name: Rust toolchain (rust-toolchain.toml)
        run: rustup show active-toolchain || rustup toolchain install
      - name: Debian's Chromium for the browser tests
        run: sudo apt-get update -qq && sudo apt-get install -y -qq chromium || sudo snap install chromium
      - name: Every test (the README's test command)
        run: cargo xtask test
      - name: The site, the single file and the zip
        run: cargo xtask dist --no-build
      - name: Attach the single file and the zip to the release
        if: startsWith(github.ref, 'refs/tags/')
        env:
          GH_TOKEN: ${{ github.token }}
          TAG: ${{ github.ref_name }}
        run: |
          cp dist.zip "power-assist-lab-${TAG}.zip"
          gh release create "$TAG" dist/power-assist-lab.html "power-assist-lab-${TAG}.zip" \
            --title "Power Assist Lab $TAG" \
            --notes "Open power-assist-lab.html in a browser (no install, works offline), or unzip the site onto any static host. See docs/teaching/ for the teacher's guide."
      - uses: actions/upload-pages-artifact@v3
        with:
          path: dist

  pages:
    needs: build
    runs-on: ubuntu-latest
    permissions:
      pages: write
      id-token: write
    environment:
      name: github-pages
      url: ${{ steps.deployment.outputs.page_url }}
    steps:
      - id: deployment
        uses: actions/deploy-pages@v4
