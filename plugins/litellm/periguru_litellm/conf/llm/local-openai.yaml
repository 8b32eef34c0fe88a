# A local OpenAI-compatible server (llama.cpp server, vLLM, LM Studio, Ollama's /v1): no key needed.
# Start it, then: periguru +llm=local-openai llm.model=openai/NAME llm.api_base=http://127.0.0.1:8080/v1
defaults:
  - litellm
  - _self_
model: openai/local
api_base: http://127.0.0.1:8080/v1
mode: text
use_image: false
timeout_s: 120.0
retries: 1
