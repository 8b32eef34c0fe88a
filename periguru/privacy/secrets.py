"""API keys and other secrets never reach a log, an episode file or a report.

`scrub(text)` replaces every secret this process knows of (the values of environment variables
named like keys: *_API_KEY, *_TOKEN, *_SECRET, *PASSWORD*, ...) and anything shaped like a key
(`sk-...`, `Bearer ...`, `api_key=...`) with `***`. `scrub_data` does the same through a JSON-like
value and also hides the values under key-like names. `install_log_scrubber()` scrubs every log
record this process makes.
"""

from __future__ import annotations

import logging
import os
import re
from pathlib import Path
from typing import Any

HIDDEN = "***"
SECRET_NAME = re.compile(
    r"(?i)(api[_-]?key|secret|(?:^|[_-])token$|password|passwd|authorization|credential|private[_-]?key)"
)
KEY_SHAPES = re.compile(
    r"\b(?:sk|pk|rk)-[A-Za-z0-9_\-]{12,}"  # OpenAI, Anthropic (sk-ant-...), and the like
    r"|\bAIza[0-9A-Za-z_\-]{30,}"  # Google
    r"|\b(?:ghp|gho|ghs|github_pat|xox[abp]|hf)_[A-Za-z0-9_]{16,}"  # GitHub, Slack, Hugging Face
    r"|(?i:bearer)\s+[A-Za-z0-9._\-]{12,}"
    r"|(?i:(?:api[_-]?key|token|secret)[\"']?\s*[:=]\s*[\"']?)[A-Za-z0-9._\-]{8,}"
)
MIN_SECRET_LENGTH = 8  # shorter values (a "0", a "true") are not worth hiding and would mangle text


def known_secrets() -> list[str]:
    values = {v for k, v in os.environ.items() if SECRET_NAME.search(k) and len(v) >= MIN_SECRET_LENGTH}
    return sorted(values, key=len, reverse=True)


def scrub(text: str) -> str:
    for secret in known_secrets():
        text = text.replace(secret, HIDDEN)
    return KEY_SHAPES.sub(lambda m: _mask_shape(m.group(0)), text)


def _mask_shape(found: str) -> str:
    """Keep what names the secret (`Bearer `, `api_key=`), hide its value."""
    named = re.match(r"(?i)((?:bearer)\s+|(?:api[_-]?key|token|secret)[\"']?\s*[:=]\s*[\"']?)", found)
    return (named.group(1) if named else "") + HIDDEN


def scrub_data(value: Any, name: str = "") -> Any:
    if isinstance(value, dict):
        return {k: scrub_data(v, str(k)) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [scrub_data(v, name) for v in value]
    if isinstance(value, str):
        return HIDDEN if name and SECRET_NAME.search(name) and value else scrub(value)
    return value


def scrub_folder(folder: Path) -> None:
    """Rewrite the text files of `folder` without secrets (Hydra's copy of the config and overrides)."""
    for path in sorted(Path(folder).glob("*.yaml")) if Path(folder).is_dir() else []:
        text = path.read_text()
        cleaned = scrub(text)
        if cleaned != text:
            path.write_text(cleaned)


def install_log_scrubber() -> None:
    """Every log record made from now on is scrubbed (its message formatted first)."""
    previous = logging.getLogRecordFactory()
    if getattr(previous, "periguru_scrubs", False):
        return

    def factory(*args: Any, **kwargs: Any) -> logging.LogRecord:
        record = previous(*args, **kwargs)
        try:
            message = record.getMessage()
        except Exception:  # a malformed record: leave it to logging's own error report
            return record
        cleaned = scrub(message)
        if cleaned != message or record.args:
            record.msg, record.args = cleaned, None
        return record

    factory.periguru_scrubs = True  # type: ignore[attr-defined]
    logging.setLogRecordFactory(factory)
