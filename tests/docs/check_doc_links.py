#!/usr/bin/env python3
"""Check that every relative link and image in the documentation resolves to a committed file.

Usage: python3 tests/docs/check_doc_links.py [SOURCE_DIR]
       python3 tests/docs/check_doc_links.py --self-test

The documents are README.md and verification/*.md of SOURCE_DIR (default: this script's
repository). A link is `[text](target)`, `![alt](target)`, a reference definition
`[id]: target` or an HTML `<img src="target">`, outside code spans and fenced code blocks.
Absolute URLs (scheme:...) and pure anchors (#...) are not checked; the #fragment of a relative
link is dropped. A target resolves when it is a file tracked by git (`git ls-files`), or a
directory holding one: a file that exists only on disk (a build output, an untracked plot) does
not count, since a reader of the repository does not have it (issue 21).

Standard library and the git program only. Exit status: 0 every link resolves; 1 a link does
not (each printed as DOC:LINE: TARGET and why); 2 bad usage or SOURCE_DIR not a git work tree.
--self-test checks the checker on a scratch repository (a tracked, an untracked and a missing
target) and exits 0 when it classifies all of them right.
"""
import os
import re
import subprocess
import sys
import tempfile

# [text](target "title") and ![alt](target); the target may be wrapped in <...>.
INLINE = re.compile(r'!?\[(?:[^\]\\]|\\.)*\]\(\s*(<[^>]*>|[^)\s]+)(?:\s+"[^"]*")?\s*\)')
REFERENCE = re.compile(r'^\s{0,3}\[[^\]]+\]:\s*(<[^>]*>|\S+)')
IMG_SRC = re.compile(r'<img\b[^>]*\bsrc\s*=\s*["\']([^"\']+)["\']', re.IGNORECASE)
CODE_SPAN = re.compile(r'(`+)(?:.+?)\1')
SCHEME = re.compile(r'^[A-Za-z][A-Za-z0-9+.-]*:')


def documents(root):
    docs = ['README.md']
    vdir = os.path.join(root, 'verification')
    if os.path.isdir(vdir):
        docs += sorted('verification/' + n for n in os.listdir(vdir) if n.endswith('.md'))
    return [d for d in docs if os.path.isfile(os.path.join(root, d))]


def links(text):
    """(line number, target) of every link outside code, in order."""
    fence = None
    for number, line in enumerate(text.splitlines(), start=1):
        stripped = line.lstrip()
        opener = re.match(r'(```+|~~~+)', stripped)
        if fence is None and opener:
            fence = opener.group(1)[0] * 3
            continue
        if fence is not None:
            if stripped.startswith(fence):
                fence = None
            continue
        line = CODE_SPAN.sub('', line)
        for pattern in (INLINE, REFERENCE, IMG_SRC):
            for match in pattern.finditer(line):
                yield number, match.group(1).strip('<>')


def tracked_files(root):
    result = subprocess.run(['git', '-C', root, 'ls-files', '-z'], capture_output=True, text=True)
    if result.returncode != 0:
        raise RuntimeError(f'{root} is not a git work tree: {result.stderr.strip()}')
    files = set(f for f in result.stdout.split('\0') if f)
    directories = set()
    for f in files:
        parts = f.split('/')
        for i in range(1, len(parts)):
            directories.add('/'.join(parts[:i]))
    return files, directories


def check(root):
    """List of (document, line, target, reason) for every link that does not resolve."""
    files, directories = tracked_files(root)
    root_abs = os.path.realpath(root)
    bad = []
    for doc in documents(root):
        with open(os.path.join(root, doc), encoding='utf-8') as f:
            text = f.read()
        for number, target in links(text):
            if not target or target.startswith('#') or SCHEME.match(target):
                continue
            path = target.split('#', 1)[0].split('?', 1)[0]
            if not path:
                continue
            resolved = os.path.normpath(os.path.join(root_abs, os.path.dirname(doc), path))
            relative = os.path.relpath(resolved, root_abs)
            if relative.startswith('..'):
                bad.append((doc, number, target, 'points outside the repository'))
            elif relative in files or relative in directories:
                continue
            elif os.path.exists(resolved):
                bad.append((doc, number, target, 'exists on disk but is not tracked by git'))
            else:
                bad.append((doc, number, target, 'does not exist'))
    return bad


def self_test():
    with tempfile.TemporaryDirectory() as root:
        def write(name, text):
            os.makedirs(os.path.dirname(os.path.join(root, name)) or root, exist_ok=True)
            with open(os.path.join(root, name), 'w', encoding='utf-8') as f:
                f.write(text)
        write('README.md', '[ok](verification/a.png) [dir](verification) [web](https://x.org/y)\n'
                           '`[code](nowhere.md)` [anchor](#top)\n```\n[fenced](nowhere.md)\n```\n')
        write('verification/a.png', 'x')
        write('verification/DOC.md', '![untracked](b.png)\n[missing](c.md#s)\n'
                                     '[up](../../outside.md)\n<img src="a.png">\n[ref]: a.png\n')
        git = ['git', '-C', root, '-c', 'user.name=t', '-c', 'user.email=t@t']
        subprocess.run(git + ['init', '-q'], check=True)
        subprocess.run(git + ['add', 'README.md', 'verification/a.png', 'verification/DOC.md'],
                       check=True)
        write('verification/b.png', 'x')  # on disk, never added
        got = [(doc, line, target) for doc, line, target, _ in check(root)]
    want = [('verification/DOC.md', 1, 'b.png'), ('verification/DOC.md', 2, 'c.md#s'),
            ('verification/DOC.md', 3, '../../outside.md')]
    if got != want:
        print(f'self-test failed: got {got}, want {want}', file=sys.stderr)
        return 1
    print('self-test: 3 bad links found of 9, as built')
    return 0


def main(argv):
    if len(argv) == 2 and argv[1] == '--self-test':
        return self_test()
    if len(argv) > 2 or (len(argv) == 2 and argv[1].startswith('-')):
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    root = argv[1] if len(argv) == 2 else os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    try:
        bad = check(root)
    except RuntimeError as error:
        print(f'check_doc_links: {error}', file=sys.stderr)
        return 2
    for doc, number, target, reason in bad:
        print(f'{doc}:{number}: {target}: {reason}')
    checked = len(documents(root))
    if bad:
        print(f'{len(bad)} link(s) of {checked} documents do not resolve to a committed file',
              file=sys.stderr)
        return 1
    print(f'every relative link of {checked} documents resolves to a committed file')
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
