"""The toplevel's input: lines from a tty or a pipe, gathered into one clause at a time.

A clause ends at an end token (`.` followed by layout or `%`), found by the reader's own
tokenizer (reader_lex: quotes, 0'c, comments as the parser sees them). Each line is scanned
once: the scan restarts only from an unterminated quoted item or block comment, so reading a
clause of n lines costs O(n), and the clause is parsed once, by the caller.

What the data is:
  ClauseBuffer.done   list[str]  # lines scanned for good: no end token, nothing left open
  ClauseBuffer.tail   str        # text from the first still-open token (a quote, a comment)
"""

from __future__ import annotations

import os
from pathlib import Path

from iras.logic.reader_lex import tokens

PROMPT = "?- "
CONTINUATION = "|    "
HISTORY = Path(os.path.expanduser("~/.iras_history"))
_OPEN = ("unterminated quoted atom", "unterminated string", "unterminated back-quoted string",
         "unterminated block comment")


class LineSource:
    """Lines from readline (a tty) or from a pipe, with one line of push-back."""

    def __init__(self, stdin, stdout, interactive: bool):
        self.stdin, self.stdout, self.interactive = stdin, stdout, interactive
        self.pushed: list[str] = []
        self.readline = None
        if interactive:
            try:
                import readline

                self.readline = readline
                try:
                    readline.read_history_file(HISTORY)
                except OSError:
                    pass
            except ImportError:
                self.readline = None

    def read(self, prompt: str) -> str:
        """Return one line without its newline; raise EOFError at the end."""
        if self.pushed:
            return self.pushed.pop()
        if self.interactive:
            return input(prompt)
        self.stdout.write(prompt)
        self.stdout.flush()
        line = self.stdin.readline()
        if not line:
            raise EOFError
        return line.rstrip("\n")

    def push(self, line: str) -> None:
        self.pushed.append(line)

    def save_history(self) -> None:
        if self.readline is not None:
            try:
                self.readline.write_history_file(HISTORY)
            except OSError:
                pass


class ClauseBuffer:
    """The lines of one clause; `add` scans only the new text and says where the clause ends."""

    def __init__(self) -> None:
        self.done: list[str] = []
        self.tail = ""

    def add(self, line: str) -> int | None:
        """Add a line; return the offset in `tail` just after the clause's end token, or None."""
        self.tail += line + "\n"
        for kind, value, start, end, _ in tokens(self.tail):
            if kind == "end":
                return end
            if kind == "bad" and value in _OPEN and _continues(self.tail, value):
                # open until a later line: the next scan starts at this token
                if start:
                    self.done.append(self.tail[:start])
                    self.tail = self.tail[start:]
                return None
        self.done.append(self.tail)
        self.tail = ""
        return None

    def text(self, upto: int | None = None) -> str:
        """The clause text so far (up to offset `upto` of the tail), without the last newline."""
        tail = self.tail if upto is None else self.tail[:upto]
        return ("".join(self.done) + tail).rstrip("\n")


def _has_token(text: str) -> bool:
    """Whether `text` holds more than layout and comments."""
    return next(tokens(text))[0] != "eof"


def _continues(tail: str, what: str) -> bool:
    """Whether an unterminated item goes on after `tail`: a block comment does; a quoted
    item only when the line ends with a backslash continuation (an odd run of backslashes)."""
    if what.endswith("comment"):
        return True
    body = tail[:-1]
    run = len(body) - len(body.rstrip("\\"))
    return run % 2 == 1


def read_clause_text(src: LineSource, engine=None) -> str | None:
    """Read lines until they hold a complete clause; None at end of input.

    When a line holds more than one clause (`X = 1. Y = 2.`), the first is returned and the
    rest is pushed back as the next input. At end of input, an unfinished clause is returned
    as it is (the parser then reports what is missing). `engine` is not needed (the end token
    does not depend on the operators); it is accepted for the callers that pass it.
    """
    buf = ClauseBuffer()
    prompt = PROMPT
    started = False
    while True:
        try:
            line = src.read(prompt)
        except EOFError:
            text = buf.text()
            return text if started and _has_token(text) else None
        if not started and not line.strip():
            continue
        started = True
        end = buf.add(line)
        if end is not None:
            rest = buf.tail[end:]
            if _has_token(rest):  # more than layout and comments: the next input
                src.push(rest.rstrip("\n"))
            return buf.text(end)
        prompt = CONTINUATION
