"""Which glyphs of the families the labeller may learn from or be tuned on (Remix, Codicons, Elusive,
Phosphor; never Font Awesome, whose answer key is answer_keys/fontawesome5.yaml) mean one of its
glyphs: the family's name, without its style suffix, listed under the Material Icons name it means.

`meaning` gives every glyph one of three answers: the Material glyph it means (a positive to learn,
filled or outlined as the family draws it), NO_LABEL (a glyph that means none of them: the reject
class learns it), or None (a near name not listed, e.g. "home-gear": neither, to stay out of the
way)."""

from __future__ import annotations

import re

from .families import FamilyGlyph

NO_LABEL = ""
STYLE_SUFFIX = re.compile(r"-(line|fill|filled|bold|light|thin|duotone|empty|full|outline|alt)$")
OUTLINED_STYLES = ("line", "bold", "light", "thin", "empty", "outline")
# filled glyph -> its outlined twin, where the labeller knows both
OUTLINED = {
    "favorite": "favorite_border",
    "star": "star_border",
    "bookmark": "bookmark_border",
    "delete": "delete_outline",
    "person": "person_outline",
    "lock": "lock_outline",
    "notifications": "notifications_none",
    "email": "mail_outline",
    "chat": "chat_bubble_outline",
}
MEANS = {
    "search": "search search-2 magnifying-glass search-alt",
    "favorite": "heart heart-3 heart-straight",
    "delete": "delete-bin delete-bin-2 delete-bin-3 delete-bin-4 delete-bin-5 delete-bin-6 delete-bin-7 trash "
    "trash-simple trashcan",
    "settings": "settings settings-3 gear gear-six cog cogs settings-gear",
    "menu": "menu list three-bars lines",
    "person": "user user-3 person torso",
    "account_circle": "account-circle user-circle",
    "person_add": "user-add user-plus person-add",
    "person_remove": "user-minus user-unfollow",
    "group": "group team users users-three",
    "home": "home home-2 home-3 home-4 house house-simple house-line",
    "notifications": "notification notification-3 bell bell-simple",
    "notifications_off": "notification-off bell-slash bell-simple-slash",
    "email": "mail envelope envelope-simple",
    "drafts": "mail-open envelope-open envelope-simple-open mail-read",
    "chat": "chat-1 chat-3 message message-2 chat chat-circle chat-teardrop comment comment-alt",
    "sms": "chat-dots chat-circle-dots chat-teardrop-dots message-3 chat-centered-dots",
    "add": "add plus",
    "add_box": "add-box plus-square",
    "add_circle_outline": "add-circle plus-circle plus-sign",
    "remove_circle_outline": "indeterminate-circle minus-circle remove-circle",
    "close": "close x remove-close",
    "check": "check ok",
    "check_circle": "checkbox-circle check-circle ok-circle",
    "done_all": "check-double checks",
    "star": "star",
    "bookmark": "bookmark bookmark-simple",
    "share": "share share-network share-alt",
    "camera_alt": "camera",
    "mic": "mic microphone",
    "play_arrow": "play",
    "play_circle_outline": "play-circle",
    "more_horiz": "more dots-three kebab-horizontal",
    "more_vert": "more-2 dots-three-vertical kebab-vertical",
    "arrow_back": "arrow-left",
    "shopping_cart": "shopping-cart shopping-cart-simple",
    "lock": "lock lock-simple",
    "logout": "logout-box-r sign-out log-out",
    "send": "send-plane paper-plane-right send",
    "edit": "edit pencil pencil-simple pencil-alt",
    "calendar_today": "calendar calendar-blank",
    "schedule": "time clock",
    "history": "history clock-counter-clockwise",
    "place": "map-pin map-marker",
    "map": "map map-2 map-trifold",
    "image": "image image-2 picture photo",
    "link": "link link-simple",
    "download": "download download-2 download-simple",
    "filter_list": "filter filter-3 funnel list-filter",
    "tune": "equalizer sliders-horizontal faders-horizontal",
    "flag": "flag",
    "local_fire_department": "fire flame",
    "local_cafe": "cup coffee",
    "local_shipping": "truck",
    "flight": "plane airplane",
    "directions_bus": "bus",
    "emoji_events": "trophy",
    "explore": "compass compass-3 compass-discover",
    "visibility_off": "eye-off eye-slash eye-close eye-closed",
    "volume_off": "volume-mute speaker-slash speaker-x volume-off mute",
    "wb_sunny": "sun",
    "info_outline": "information info info-circle",
    "help_outline": "question question-sign",
    "report_gmailerrorred": "error-warning warning-circle warning-octagon exclamation-sign",
    "refresh": "refresh arrow-clockwise sync",
    "replay": "arrow-counter-clockwise",
    "repeat": "repeat repeat-2",
    "shuffle": "shuffle random",
    "skip_next": "skip-forward step-forward",
    "skip_previous": "skip-back step-backward",
    "print": "printer print",
    "qr_code_scanner": "qr-scan qr-scan-2 qr-code qrcode",
    "translate": "translate translate-2",
    "rss_feed": "rss",
    "attach_file": "attachment-2 paperclip paper-clip",
    "archive": "archive archive-box",
    "inbox": "inbox",
    "picture_as_pdf": "file-pdf",
    "description": "file-text",
    "newspaper": "newspaper",
    "storefront": "store store-2 storefront",
    "restaurant": "restaurant restaurant-2 fork-knife",
    "hotel": "hotel-bed bed",
    "school": "graduation-cap",
    "sports_soccer": "football soccer-ball",
    "speed": "speed dashboard-3 gauge",
    "dashboard": "dashboard squares-four",
    "table_chart": "table table-2",
    "sticky_note_2": "sticky-note sticky-note-2",
    "movie": "movie film clapperboard film-strip",
    "videocam": "vidicon video-camera video",
    "call": "phone",
    "credit_card": "bank-card credit-card",
    "content_copy": "file-copy copy",
    "push_pin": "pushpin push-pin pin",
    "receipt_long": "bill receipt",
    "block": "forbid prohibit ban-circle",
    "fitness_center": "barbell",
    "campaign": "megaphone bullhorn",
    "badge": "identification-badge",
    "menu_book": "book-open",
    "trending_up": "line-chart chart-line-up trend-up",
    "navigation": "navigation navigation-arrow",
    "sort": "sort-desc sort-descending",
    "auto_awesome": "magic magic-wand sparkle",
    "today": "calendar-event",
    "folder_zip": "folder-zip file-zip",
}
_MEANING = {name: glyph for glyph, names in MEANS.items() for name in names.split()}
_NUMBERED = re.compile(r"-\d+$")


def split_style(glyph: FamilyGlyph) -> tuple[str, str]:
    """(name without style, style): "heart-fill" -> ("heart", "fill"), "regular/heart" -> ("heart", "regular")."""
    style, _, name = glyph.name.rpartition("/")
    match = STYLE_SUFFIX.search(name)
    if match and name[: match.start()]:
        return name[: match.start()], match.group(1)
    return name, style


def meaning(glyph: FamilyGlyph) -> str | None:
    """The Material glyph it means, NO_LABEL, or None (a near name: neither)."""
    name, style = split_style(glyph)
    meant = _MEANING.get(name)
    if meant:
        return OUTLINED.get(meant, meant) if style in OUTLINED_STYLES else meant
    if _MEANING.get(_NUMBERED.sub("", name)) or name in MEANS:
        return None
    return NO_LABEL


def accepted(glyph: FamilyGlyph) -> frozenset[str]:
    """Right labels when measuring (a filled or outlined twin is right for either style)."""
    meant = meaning(glyph)
    if not meant:
        return frozenset()
    filled = next((f for f, o in OUTLINED.items() if o == meant), meant)
    return frozenset({filled, OUTLINED.get(filled, filled)})
