# Example GitHub Actions workflow: regenerate the certificates, re-prove them, diff them
# against the committed tree, and post the Markdown summary on the pull request.
# Copy to .github/workflows/certificates.yml.  The recipe is docs/ci.md; the script it
# calls (scripts/ci-certificates.sh) is what `make test` exercises.
name: certificates

on:
  pull_request:
  push:
    branches: [main]

permissions:
  contents: read
  pull-requests: write   # to comment on the pull request (read-only for pull requests from forks)

jobs:
  certificates:
    runs-on: ubuntu-latest
    timeout-minutes: 90
    steps:
      - uses: actions/checkout@v4

      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"

      - name: Install subdivcert and its pinned dependencies
        run: make install        # creates .venv/; in your own repository: pip install your pinned subdivcert

      - name: Regenerate, re-prove, diff
        # this repository: every producer; a quicker guard is `--only core`.
        # your repository: --committed certs --regenerate 'python make_certificates.py --out "$1"'
        run: scripts/ci-certificates.sh --python .venv/bin/python --jobs 2 --markdown certificates-diff.md

      - name: Post the summary on the pull request
        if: failure() && github.event_name == 'pull_request' && hashFiles('certificates-diff.md') != ''
        env:
          GH_TOKEN: ${{ github.token }}
        run: gh pr comment "${{ github.event.pull_request.number }}" --body-file certificates-diff.md

      - name: Keep the summary
        if: always() && hashFiles('certificates-diff.md') != ''
        uses: actions/upload-artifact@v4
        with:
          name: certificates-diff
          path: certificates-diff.md
