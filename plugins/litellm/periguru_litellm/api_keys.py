"""Which environment variable holds the API key of a litellm model string."""

from __future__ import annotations

import os

PROVIDER_KEYS = {
    "openai": "OPENAI_API_KEY",
    "azure": "AZURE_API_KEY",
    "anthropic": "ANTHROPIC_API_KEY",
    "gemini": "GEMINI_API_KEY",
    "mistral": "MISTRAL_API_KEY",
    "groq": "GROQ_API_KEY",
    "deepseek": "DEEPSEEK_API_KEY",
    "openrouter": "OPENROUTER_API_KEY",
    "together_ai": "TOGETHERAI_API_KEY",
    "cohere": "COHERE_API_KEY",
    "xai": "XAI_API_KEY",
    "fireworks_ai": "FIREWORKS_AI_API_KEY",
}
MODEL_PREFIXES = {
    "gpt-": "openai",
    "o1": "openai",
    "o3": "openai",
    "o4": "openai",
    "chatgpt": "openai",
    "claude": "anthropic",
    "gemini": "gemini",
    "mistral": "mistral",
    "deepseek": "deepseek",
}
KEYLESS_PLACEHOLDER = "no-key-needed"  # what litellm is given for a local server that wants none
KEYLESS_PROVIDERS = {"ollama", "ollama_chat", "hosted_vllm", "lm_studio", "llamafile", "vertex_ai", "bedrock"}


def provider_of(model: str) -> str:
    if "/" in model:
        return model.split("/", 1)[0].lower()
    lowered = model.lower()
    return next((p for prefix, p in MODEL_PREFIXES.items() if lowered.startswith(prefix)), "")


def key_variable(model: str, api_base: str = "") -> str:
    """The variable to read, or "" when none is needed (a local server, a keyless provider)."""
    provider = provider_of(model)
    if provider in KEYLESS_PROVIDERS or (api_base and provider in ("", "openai")):
        return ""
    return PROVIDER_KEYS.get(provider, "")


def read_api_key(model: str, api_base: str, api_key_env: str, option: str) -> tuple[str, str | None]:
    """(the variable, its key): the key, a placeholder for a keyless server, or None where litellm
    itself must find one. A variable that is needed but unset fails now, naming it and `option`
    (the setting that names another: "llm.api_key_env")."""
    from periguru.errors import PeriguruError

    variable = api_key_env or key_variable(model, api_base)
    if not variable:
        return variable, KEYLESS_PLACEHOLDER if api_base else None
    key = os.environ.get(variable, "").strip()
    if not key:
        raise PeriguruError(
            f"the model {model!r} needs an API key in the environment variable {variable}, which is not set: "
            f"export {variable}=... (or name another variable with {option}=NAME)"
        )
    return variable, key
