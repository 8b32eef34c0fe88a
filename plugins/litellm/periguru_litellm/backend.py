"""Backend `litellm`: one chat completion per step, in function-calling or plain-text mode, with
timeouts, retries with exponential backoff, and tokens and cost per step."""

from __future__ import annotations

import os
import time

from periguru.episode import Usage
from periguru.errors import PeriguruError
from periguru.llms.action_tools import ACTION_TOOLS, tool_call_text
from periguru.llms.chat_messages import chat_messages
from periguru.logging_policy import quiet_third_party_loggers
from periguru.stages import Prompt, Reply

from .api_keys import read_api_key

MODES = ("tools", "text")
RETRY_STATUSES = {408, 409, 425, 429}


def import_litellm():
    """litellm, imported on first use with its bundled price map (no network at import)."""
    os.environ.setdefault("LITELLM_LOCAL_MODEL_COST_MAP", "True")
    os.environ.setdefault("LITELLM_TELEMETRY", "False")
    try:
        import litellm
    except ImportError as error:
        raise PeriguruError(
            f"the litellm backend needs the litellm package ({error}); install it with: pip install ./plugins/litellm"
        ) from None
    litellm.telemetry = False
    litellm.suppress_debug_info = True
    quiet_third_party_loggers()  # litellm's import adds its own console handler: one line per record
    return litellm


def _status(error: Exception) -> int | None:
    status = getattr(error, "status_code", None)
    return int(status) if isinstance(status, int) else None


def _retryable(litellm, error: Exception) -> bool:
    transient = tuple(
        getattr(litellm, name)
        for name in (
            "Timeout",
            "APIConnectionError",
            "RateLimitError",
            "InternalServerError",
            "ServiceUnavailableError",
            "APIResponseValidationError",
        )
        if hasattr(litellm, name)
    )
    status = _status(error)
    if status is not None:
        return status in RETRY_STATUSES or status >= 500
    return isinstance(error, transient)


_CONNECTION_ERRORS = ("ConnectError", "APIConnectionError", "ConnectTimeout")


def _connection_failure(error: BaseException) -> str | None:
    """What went wrong when the server could not be reached at all (litellm reports a refused
    connection as InternalServerError, HTTP 500): found in the exception's chain."""
    seen: set[int] = set()
    cause: BaseException | None = error
    while cause is not None and id(cause) not in seen:
        seen.add(id(cause))
        if isinstance(cause, ConnectionRefusedError):
            return "connection refused (is the server running, and is api_base right?)"
        if isinstance(cause, OSError) and "Name or service not known" in str(cause):
            return "the server's name does not resolve (check api_base, or the network)"
        if type(cause).__name__ in _CONNECTION_ERRORS:
            found = (
                _connection_failure(cause.__cause__ or cause.__context__)
                if (cause.__cause__ or cause.__context__)
                else None
            )
            return found or f"cannot connect: {' '.join(str(cause).split())[:200]}"
        cause = cause.__cause__ or cause.__context__
    return None


def _describe(error: Exception) -> str:
    connection = _connection_failure(error)
    if connection:
        return f"connection error: {connection}"
    status = _status(error)
    text = " ".join(str(error).split())
    return f"{type(error).__name__}{f' (HTTP {status})' if status else ''}: {text[:300]}"


class LitellmLlm:
    """Any model litellm knows (`gpt-4o`, `anthropic/claude-sonnet-4-5`, `gemini/gemini-2.5-flash`)
    or an OpenAI-compatible server (`model=openai/NAME api_base=http://host:port/v1`)."""

    def __init__(
        self,
        model: str = "gpt-4o",
        api_base: str = "",
        api_key_env: str = "",
        mode: str = "tools",
        use_image: bool = True,
        image_max_side: int = 1280,
        image_detail: str = "auto",
        temperature: float = 0.0,
        max_tokens: int = 512,
        timeout_s: float = 60.0,
        retries: int = 3,
        backoff_s: float = 2.0,
        max_backoff_s: float = 30.0,
        input_cost_per_token: float = 0.0,
        output_cost_per_token: float = 0.0,
        extra: dict | None = None,
    ):
        if not model:
            raise PeriguruError("the litellm backend needs a model, e.g. llm.model=gpt-4o")
        if mode not in MODES:
            raise PeriguruError(f"llm.mode must be one of {', '.join(MODES)}, got {mode!r}")
        if timeout_s <= 0 or retries < 0 or backoff_s < 0:
            raise PeriguruError("llm.timeout_s must be > 0, llm.retries and llm.backoff_s >= 0")
        self.model, self.api_base, self.mode = model, api_base, mode
        self.use_image, self.image_max_side, self.image_detail = use_image, image_max_side, image_detail
        self.temperature, self.max_tokens = temperature, max_tokens
        self.timeout_s, self.retries, self.backoff_s, self.max_backoff_s = timeout_s, retries, backoff_s, max_backoff_s
        self.input_cost_per_token, self.output_cost_per_token = input_cost_per_token, output_cost_per_token
        self.extra = dict(extra or {})
        self.api_key_env, self.api_key = read_api_key(model, api_base, api_key_env, "llm.api_key_env")
        self._litellm = None

    def _library(self):
        if self._litellm is None:
            litellm = import_litellm()
            if self.api_key is None:
                missing = litellm.validate_environment(self.model).get("missing_keys") or []
                if missing:
                    raise PeriguruError(
                        f"the model {self.model!r} needs {', '.join(missing)} in the environment, which is not set"
                    )
            self._litellm = litellm
        return self._litellm

    def request(self, prompt: Prompt) -> dict:
        """The keyword arguments of the completion call (without the key)."""
        kwargs = {
            "model": self.model,
            "messages": chat_messages(prompt, self.use_image, self.image_max_side, self.image_detail),
            "temperature": self.temperature,
            "max_tokens": self.max_tokens,
            "timeout": self.timeout_s,
        }
        if self.api_base:
            kwargs["api_base"] = self.api_base
        if self.mode == "tools":
            kwargs["tools"] = ACTION_TOOLS
            kwargs["tool_choice"] = "auto"
        kwargs.update(self.extra)
        return kwargs

    def decide(self, prompt: Prompt) -> Reply:
        litellm = self._library()
        kwargs = self.request(prompt)
        if self.api_key:
            kwargs["api_key"] = self.api_key
        attempts = self.retries + 1
        for attempt in range(attempts):
            try:
                response = litellm.completion(num_retries=0, max_retries=0, **kwargs)
                break
            except Exception as error:  # litellm maps every provider's failure onto its own classes
                if not _retryable(litellm, error):
                    raise PeriguruError(f"{self.model} refused the request: {_describe(error)}") from None
                if attempt + 1 == attempts:
                    raise PeriguruError(
                        f"{self.model} gave no answer after {attempts} tries "
                        f"(timeout {self.timeout_s:g} s each); last: {_describe(error)}"
                    ) from None
                time.sleep(min(self.max_backoff_s, self.backoff_s * 2**attempt))
        return Reply(text=self._text(response), usage=self._usage(litellm, response), backend="litellm")

    def _text(self, response) -> str:
        try:
            message = response.choices[0].message
        except (AttributeError, IndexError):
            return ""
        content = (message.content or "").strip()
        calls = getattr(message, "tool_calls", None) or []
        if not calls:
            return content
        call = calls[0].function
        line = f"Function: {tool_call_text(call.name, call.arguments)}"
        return f"{content}\n{line}" if content else line

    def _usage(self, litellm, response) -> Usage:
        usage = getattr(response, "usage", None)
        prompt_tokens = int(getattr(usage, "prompt_tokens", 0) or 0)
        completion_tokens = int(getattr(usage, "completion_tokens", 0) or 0)
        if self.input_cost_per_token or self.output_cost_per_token:
            cost = prompt_tokens * self.input_cost_per_token + completion_tokens * self.output_cost_per_token
        else:
            try:
                cost = float(
                    sum(
                        litellm.cost_per_token(
                            model=self.model, prompt_tokens=prompt_tokens, completion_tokens=completion_tokens
                        )
                    )
                )
            except Exception:  # a model litellm has no price for (a local server) costs nothing known
                cost = 0.0
        return Usage(prompt_tokens, completion_tokens, cost)
