"""The hooks a plugin implements. Each collecting hook receives `register(name, cls)`.

    from periguru import hookimpl

    @hookimpl
    def register_detectors(register):
        register("mydetector", MyDetector)
"""
import pluggy

hookspec = pluggy.HookspecMarker("periguru")
hookimpl = pluggy.HookimplMarker("periguru")


@hookspec
def register_cameras(register):
    """Register camera classes: `capture() -> Frame`."""


@hookspec
def register_rectifiers(register):
    """Register rectifier classes: `rectify(frame) -> image`."""


@hookspec
def register_detectors(register):
    """Register widget detector classes: `detect(image) -> [Element]`."""


@hookspec
def register_ocrs(register):
    """Register OCR classes: `read(image) -> [Element]`."""


@hookspec
def register_icon_labellers(register):
    """Register icon labeller classes: `label(image, elements) -> [Element]`."""


@hookspec
def register_clusterers(register):
    """Register list clusterer classes: `group(elements, size) -> [Element]`."""


@hookspec
def register_sorters(register):
    """Register sorter classes: `arrange(elements, size) -> (tree, order)`."""


@hookspec
def register_formatters(register):
    """Register formatter classes: `render(screen, history) -> PromptParts`."""


@hookspec
def register_retrievers(register):
    """Register retriever classes: `nearest(task, app) -> [Example]`."""


@hookspec
def register_llms(register):
    """Register LLM backend classes: `decide(prompt) -> Reply`."""


@hookspec
def register_actuators(register):
    """Register actuator classes: `perform(action, screen) -> Outcome`."""


@hookspec
def register_configs(config_store):
    """Store extra structured configs in Hydra's ConfigStore (the host already stores one typed
    schema per registered plugin, under `schema/<stage>/<name>`)."""


@hookspec
def config_search_paths():
    """Return Hydra config search paths (e.g. `pkg://my_plugin.conf`) holding your YAML groups."""
