"""Which environment variable holds the API key of a litellm model string."""

from __future__ import annotations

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
