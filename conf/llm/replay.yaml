# Reruns a benchmark from the reply cache: no model is called; a prompt never seen is an error.
# Empty cache_dir: $PERIGURU_REPLY_CACHE, else ~/.cache/periguru/replies. It follows llm_cache.dir
# when the primary config has one.
# Empty backend/model: the only backend/model recorded in that folder.
name: replay
cache_dir: ${oc.select:llm_cache.dir,""}   # the same folder the recording run wrote to
backend: ""
model: ""
