#!/usr/bin/env python3
"""The docs' examples, run (issue 19): every command block and every scenario example of
docs/*.md and README.md is run or written, and what the doc quotes is compared with what the
program gives today.

A fenced block is tested according to the HTML comment on the line just before it (Markdown
does not show it):

  <!-- doc-test: run -->          each "$ command" line is run (bash, in one shell per block,
                                  in a scratch folder whose assets/ is the source tree's and
                                  whose PATH starts with pilsim's folder); the lines after it,
                                  up to the next "$ ", are its expected output (stdout and
                                  stderr together). A line "..." stands for any lines. A
                                  command that exits non-zero fails the test unless the next
                                  command is "echo $?" (which then shows the status).
  <!-- doc-test: run nocompare -->  run, check the exit status only (output that is not
                                  the same from run to run: frame rates, GL drivers)
  <!-- doc-test: run status=2 -->   every pilsim command of the block exits with 2 (bad
                                  input examples)
  <!-- doc-test: run tol=0.02 -->   numbers within 2 % (relative) count as equal (the physical
                                  world's NT includes wall-clock planning)
  <!-- doc-test: file=NAME -->     the block is written to NAME in the scratch folder (a
                                  scenario the next commands use); JSON blocks must parse;
                                  with "wrap" a fragment is wrapped in { } first
  <!-- doc-test: compare=PATH -->  the block is a file the commands wrote (PATH in the scratch
                                  folder); with "excerpt" the block's lines are some of the
                                  file's lines, matched by their first field
  <!-- doc-test: skip REASON -->   not run; REASON says why and which tested block stands in

Every fenced block with a "$ " line and every ```json block must carry a marker: a command or
an example the test does not know about fails the test. Comparisons collapse runs of blanks
and ignore the wall-clock parts listed in VOLATILE.

A pilsim command line that writes a folder (--out) and was run before, on this page or an
earlier one, is not run again: its output and status are reused.

Figures change when the program does. To rewrite every quoted output and file excerpt with
what the program gives now, run

  PILSIM_UPDATE_DOCS=1 ctest --test-dir build -L docs      (or: tools/doc_test.py --update)

then read the diff (git diff docs/) before committing it.
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

MARK = re.compile(r'^\s*<!--\s*doc-test:\s*(.*?)\s*-->\s*$')
FENCE = re.compile(r'^(\s*)```(\S*)\s*$')
NUM = re.compile(r'-?\d+(?:\.\d+)?(?:e[-+]?\d+)?')
# wall-clock figures: the captured groups are not compared
VOLATILE = [
    re.compile(r'episodes in ([0-9.]+) s with (\d+) jobs'),
    re.compile(r'^pilsim [a-z-]+: (.*OpenGL.*)$'),  # the GL driver
    re.compile(r'detector time per frame: median ([0-9.]+) ms, p95 ([0-9.]+) ms'),
    re.compile(r'(\d+) frames in ([0-9.]+) s \(([0-9.]+) fps\)'),
    re.compile(r'detector: ([0-9.]+) ms per frame'),
]


# lines left out of what a command printed: progress reports (on standard error, in whatever
# order the jobs finish)
PROGRESS = re.compile(r'^pilsim sweep: \d+/\d+ episodes, ')


class Block:
    def __init__(self, page, line, marker, lang, indent, body, start, end):
        self.page, self.line, self.marker, self.lang = page, line, marker, lang
        self.indent, self.body, self.start, self.end = indent, body, start, end
        self.opts, self.skip = {}, None
        if marker is not None:
            if marker.startswith('skip'):
                self.skip = marker[4:].strip()
            else:
                for tok in marker.split():
                    k, _, v = tok.partition('=')
                    self.opts[k] = v if v else True

    def where(self):
        return f'{self.page}:{self.line}'


def parse(page, text):
    lines = text.split('\n')
    blocks, i = [], 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        indent, lang = m.group(1), m.group(2)
        j = i + 1
        while j < len(lines) and not re.match(r'^\s*```\s*$', lines[j]):
            j += 1
        body = [l[len(indent):] if l.startswith(indent) else l for l in lines[i + 1:j]]
        k = i - 1
        while k >= 0 and not lines[k].strip():
            k -= 1
        mk = MARK.match(lines[k]) if k >= 0 and i - k <= 2 else None
        blocks.append(Block(page, i + 1, mk.group(1) if mk else None, lang, indent, body,
                            i + 1, j))
        i = j + 1
    return lines, blocks


def commands(body):
    """[(command, [expected lines])] of a run block"""
    out, cur, i = [], None, 0
    while i < len(body):
        l = body[i]
        if l.startswith('$ '):
            cmd = l[2:]
            while cmd.endswith('\\') and i + 1 < len(body):
                i += 1
                cmd = cmd + '\n' + body[i]
            cur = (cmd, [])
            out.append(cur)
        elif cur is not None:
            cur[1].append(l)
        i += 1
    return out


def norm(line):
    line = ' '.join(line.split())
    for v in VOLATILE:
        m = v.search(line)
        if m:
            for g in range(len(m.groups()), 0, -1):
                line = line[:m.start(g)] + '*' + line[m.end(g):]
    return line


def same_line(want, got, tol):
    a, b = norm(want), norm(got)
    if a == b:
        return True
    if not tol:
        return False
    na, nb = NUM.findall(a), NUM.findall(b)
    if len(na) != len(nb) or NUM.sub('#', a) != NUM.sub('#', b):
        return False
    for x, y in zip(na, nb):
        fx, fy = float(x), float(y)
        if abs(fx - fy) > tol * max(abs(fx), abs(fy)) + 1e-12:
            return False
    return True


def trim(lines):
    lines = [l.rstrip() for l in lines]
    while lines and not lines[0]:
        lines.pop(0)
    while lines and not lines[-1]:
        lines.pop()
    return lines


def matches(want, got, tol):
    """want may hold "..." lines (any lines)"""
    want, got = trim(want), trim(got)

    def rec(i, j):
        if i == len(want):
            return j == len(got)
        if want[i].strip() == '...':
            return any(rec(i + 1, k) for k in range(j, len(got) + 1))
        return j < len(got) and same_line(want[i], got[j], tol) and rec(i + 1, j + 1)
    return rec(0, 0)


def align(lines):
    """tab-separated output as aligned columns, for reading"""
    rows = [l.split('\t') for l in lines]
    if not any(len(r) > 1 for r in rows):
        return lines
    width = {}
    for r in rows:
        for c, cell in enumerate(r[:-1]):
            width[c] = max(width.get(c, 0), len(cell))
    return [''.join(cell.ljust(width[c] + 2) for c, cell in enumerate(r[:-1])) + r[-1]
            if len(r) > 1 else r[0] for r in rows]


class Runner:
    def __init__(self, pilsim, source, work, verbose):
        self.source, self.work, self.verbose = source, work, verbose
        self.env = dict(os.environ)
        self.env['PATH'] = os.path.dirname(os.path.abspath(pilsim)) + os.pathsep + self.env['PATH']
        self.env.pop('DISPLAY', None)  # headless, as ctest runs it
        self.cache = {}
        os.symlink(os.path.join(source, 'assets'), os.path.join(work, 'assets'))

    @staticmethod
    def cacheable(cmd):
        # the expensive ones: a pilsim command line that writes a folder
        return cmd.startswith('pilsim ') and '--out' in cmd and '\n' not in cmd

    @staticmethod
    def quiet(cmd):
        return ' -q' in cmd.split('&&')[0] + ' '

    @staticmethod
    def key(cmd):
        return re.sub(r' -q(?= |$)', '', cmd)

    def run_block(self, cmds):
        """[(output lines, status)] of each command, run in one shell"""
        # each command sees the status of the one before it ("echo $?"); a pilsim command
        # line that ran before (on this page or an earlier one) is not run again
        script = ['exec 2>&1', '__s=0']
        reused = {}
        for n, (c, _) in enumerate(cmds):
            hit = self.cache.get(self.key(c)) if self.cacheable(c) else None
            if hit and (hit[2] or not self.quiet(c)):  # a -q run does not stand for a loud one
                reused[n] = ([] if self.quiet(c) else hit[0], hit[1])
                script += [f'echo "@@doc-test {n}@@"; __s={reused[n][1]}',
                           f'echo "@@doc-test-status $__s@@"']
            else:
                script += [f'echo "@@doc-test {n}@@"; (exit $__s)', c,
                           '__s=$?; echo "@@doc-test-status $__s@@"']
        t0 = time.time()
        p = subprocess.run(['bash', '-c', '\n'.join(script)], cwd=self.work, env=self.env,
                           stdout=subprocess.PIPE, stdin=subprocess.DEVNULL, timeout=600)
        if self.verbose:
            print(f'    {time.time() - t0:5.1f} s: '
                  + '; '.join(c.split('\n')[0][:70] for n, (c, _) in enumerate(cmds)
                              if n not in reused))
        text = p.stdout.decode('utf-8', 'replace')
        parts = re.split(r'@@doc-test (\d+)@@\n', text)
        out = []
        for n, (c, _) in enumerate(cmds):
            if n in reused:
                out.append(reused[n])
                continue
            idx = parts.index(str(n)) if str(n) in parts else -1
            chunk = parts[idx + 1] if idx >= 0 else ''
            st = re.search(r'@@doc-test-status (\d+)@@\n?$', chunk)
            status = int(st.group(1)) if st else -1
            chunk = chunk[:st.start()] if st else chunk
            out.append(([l for l in chunk.split('\n') if not PROGRESS.match(l)], status))
            if self.cacheable(c):
                self.cache[self.key(c)] = (out[-1][0], out[-1][1], not self.quiet(c))
        return out


def check_page(page, runner, update, errors):
    path = os.path.join(runner.source, page)
    text = open(path, encoding='utf-8').read()
    lines, blocks = parse(page, text)
    edits = []  # (start, end, new body lines)
    for b in blocks:
        has_cmd = any(l.startswith('$ ') for l in b.body)
        if b.marker is None:
            if has_cmd:
                errors.append(f'{b.where()}: a command block without a doc-test marker')
            elif b.lang == 'json':
                errors.append(f'{b.where()}: a JSON example without a doc-test marker')
            continue
        if b.skip is not None:
            if not b.skip:
                errors.append(f'{b.where()}: "skip" needs a reason')
            continue
        o = b.opts
        known = {'run', 'nocompare', 'tol', 'file', 'wrap', 'compare', 'excerpt', 'status'}
        for k in o:
            if k not in known:
                errors.append(f'{b.where()}: unknown doc-test option "{k}"')
        if 'file' in o:
            content = '\n'.join(b.body) + '\n'
            if 'wrap' in o:
                content = '{\n' + content + '}\n'
            if b.lang == 'json' or o['file'].endswith('.json'):
                try:
                    json.loads(content)
                except ValueError as e:
                    errors.append(f'{b.where()}: not valid JSON: {e}')
            dest = os.path.join(runner.work, o['file'])
            os.makedirs(os.path.dirname(dest), exist_ok=True)
            with open(dest, 'w') as f:
                f.write(content)
        if 'run' in o:
            cmds = commands(b.body)
            if not cmds:
                errors.append(f'{b.where()}: a run block without "$ " commands')
                continue
            results = runner.run_block(cmds)
            tol = float(o['tol']) if 'tol' in o else 0.0
            new_body = []
            for n, ((cmd, want), (got, status)) in enumerate(zip(cmds, results)):
                nxt = cmds[n + 1][0] if n + 1 < len(cmds) else ''
                expect = int(o['status']) if 'status' in o and cmd.startswith('pilsim') else 0
                if status != expect and nxt.strip() != 'echo $?':
                    errors.append(f'{b.where()}: "$ {cmd}" exited {status}:\n'
                                  + '\n'.join('      ' + l for l in trim(got)[-15:]))
                ok = matches(want, got, tol)
                if not ok and 'nocompare' not in o:
                    if not update:
                        errors.append(f'{b.where()}: "$ {cmd}" printed something else.\n'
                                      '    the doc:\n' + '\n'.join('      ' + l for l in trim(want))
                                      + '\n    the program:\n'
                                      + '\n'.join('      ' + l for l in trim(got)))
                new_body.append('$ ' + cmd)
                new_body += want if ok or 'nocompare' in o else align(trim(got))
            if update and new_body != b.body:
                edits.append((b.start, b.end, b.indent, new_body))
        if 'compare' in o:
            src = os.path.join(runner.work, o['compare'])
            if not os.path.exists(src):
                errors.append(f'{b.where()}: {o["compare"]} was not written by the commands before')
                continue
            got = open(src, encoding='utf-8').read().split('\n')
            if 'excerpt' in o:
                keyed = {}
                for l in got:
                    if l.strip():
                        keyed.setdefault(l.split()[0], l)
                new_body, bad = [], []
                for l in b.body:
                    if not l.strip():
                        new_body.append(l)
                        continue
                    k = l.split()[0]
                    if k not in keyed:
                        bad.append(f'no line "{k} ..." in {o["compare"]}')
                        new_body.append(l)
                    elif not same_line(l, keyed[k], 0):
                        bad.append(f'the doc:     {norm(l)}\n      the file:    {norm(keyed[k])}')
                        new_body.append(keyed[k])
                    else:
                        new_body.append(l)
                if bad and not update:
                    errors.append(f'{b.where()}: {o["compare"]} differs:\n'
                                  + '\n'.join('      ' + x for x in bad))
                if update and bad:
                    edits.append((b.start, b.end, b.indent, align(new_body)))
            elif not matches(b.body, got, 0):
                if update:
                    edits.append((b.start, b.end, b.indent, trim(got)))
                else:
                    errors.append(f'{b.where()}: the doc quotes {o["compare"]} as it is no longer'
                                  f' (PILSIM_UPDATE_DOCS=1 rewrites it)')
    if update and edits:
        for start, end, ind, body in sorted(edits, reverse=True):
            lines[start:end] = [ind + l if l else l for l in body]
        with open(path, 'w', encoding='utf-8') as f:
            f.write('\n'.join(lines))
        print(f'doc-test: rewrote {len(edits)} block(s) of {page}')


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--pilsim', required=True, help='the pilsim program to run')
    ap.add_argument('--source', default=os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    ap.add_argument('--update', action='store_true',
                    help='rewrite the quoted outputs with what the program gives (also '
                         'PILSIM_UPDATE_DOCS=1)')
    ap.add_argument('--keep', action='store_true', help='keep the scratch folder')
    ap.add_argument('-v', '--verbose', action='store_true')
    ap.add_argument('pages', nargs='+', help='Markdown files, relative to the source tree')
    a = ap.parse_args()
    update = a.update or os.environ.get('PILSIM_UPDATE_DOCS') == '1'
    work = tempfile.mkdtemp(prefix='pilsim-doc-test-')
    errors = []
    try:
        runner = Runner(a.pilsim, os.path.abspath(a.source), work, a.verbose)
        for page in a.pages:
            t0 = time.time()
            n = len(errors)
            check_page(page, runner, update, errors)
            print(f'doc-test: {page}: {"ok" if len(errors) == n else "FAILED"} '
                  f'({time.time() - t0:.1f} s)')
    finally:
        if a.keep:
            print('doc-test: scratch folder', work)
        else:
            shutil.rmtree(work, ignore_errors=True)
    for e in errors:
        print('FAIL: ' + e)
    if errors:
        print(f'doc-test: {len(errors)} problem(s); if the program is right and the docs are '
              'stale, PILSIM_UPDATE_DOCS=1 rewrites the quoted outputs (then read git diff)')
    return 1 if errors else 0


if __name__ == '__main__':
    sys.exit(main())
