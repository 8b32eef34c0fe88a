"""Words and sentences for varied training screens, by script: Latin from the generated suite's pools,
a few short phrases in the other scripts the font catalog can write."""

from __future__ import annotations

import random

from ...generated import content
from ...render import font_catalog

LATIN_WORDS = (
    [w for name in content.FIRST + content.LAST for w in [name]]
    + content.APPS
    + content.SETTINGS
    + content.PHOTOS
    + content.HEADLINES
    + ["Settings", "Profile", "Search", "Library", "Explore", "Messages", "Offers", "Today", "Trending"]
)
LOREM = [
    "the",
    "quick",
    "brown",
    "fox",
    "jumps",
    "over",
    "lazy",
    "dog",
    "while",
    "our",
    "team",
    "ships",
    "new",
    "features",
    "every",
    "week",
    "so",
    "you",
    "can",
    "share",
    "photos",
    "plan",
    "trips",
    "track",
    "orders",
    "and",
    "chat",
    "with",
    "friends",
    "from",
    "anywhere",
    "update",
    "now",
    "free",
    "delivery",
    "on",
    "your",
    "first",
    "order",
    "limited",
    "time",
    "only",
    "terms",
    "apply",
    "tap",
    "to",
    "learn",
    "more",
    "about",
    "privacy",
    "and",
    "cookies",
]
PHRASES = {
    "cjk": [
        "设置",
        "搜索",
        "消息",
        "我的",
        "首页",
        "发现",
        "购物车",
        "立即购买",
        "天气晴朗",
        "今日推荐",
        "通知",
        "相册",
        "ホーム",
        "お知らせ",
        "設定",
        "ログイン",
        "新着情報",
        "検索する",
        "홈",
        "설정",
        "검색",
        "메시지",
        "지금 구매",
        "오늘의 추천",
        "更多内容请点击这里",
        "限时优惠活动进行中",
    ],
    "arabic": ["الإعدادات", "بحث", "الرسائل", "الصفحة الرئيسية", "تسجيل الدخول", "عرض خاص اليوم", "الملف الشخصي"],
    "hebrew": ["הגדרות", "חיפוש", "הודעות", "דף הבית", "התחברות", "מבצע מיוחד"],
    "devanagari": ["सेटिंग्स", "खोजें", "संदेश", "होम", "लॉग इन करें", "आज का ऑफ़र", "प्रोफ़ाइल"],
    "thai": ["การตั้งค่า", "ค้นหา", "ข้อความ", "หน้าแรก", "เข้าสู่ระบบ", "ข้อเสนอพิเศษ"],
    "bengali": ["সেটিংস", "অনুসন্ধান", "বার্তা", "হোম"],
    "tamil": ["அமைப்புகள்", "தேடல்", "செய்திகள்"],
    "georgian": ["პარამეტრები", "ძიება", "შეტყობინებები"],
    "cyrillic": ["Настройки", "Поиск", "Сообщения", "Главная", "Войти", "Скидки сегодня", "Профиль", "Купить сейчас"],
    "greek": ["Ρυθμίσεις", "Αναζήτηση", "Μηνύματα", "Αρχική", "Σύνδεση", "Προσφορές"],
}


def pick_script(rng: random.Random, foreign: float = 0.25) -> str:
    """Latin most of the time, else one of the other installed scripts."""
    others = [s for s in font_catalog.scripts() if s != "latin" and s in PHRASES]
    if others and rng.random() < foreign:
        return rng.choice(others)
    return "latin"


def label(rng: random.Random, script: str = "latin") -> str:
    """A short label: an app name, a setting, a tab."""
    if script != "latin":
        return rng.choice(PHRASES[script])
    return rng.choice(LATIN_WORDS)


def sentence(rng: random.Random, words: int, script: str = "latin") -> str:
    if script != "latin":
        glue = "" if script == "cjk" else " "
        return glue.join(rng.choice(PHRASES[script]) for _ in range(max(1, words // 3)))
    text = " ".join(rng.choice(LOREM) for _ in range(max(1, words)))
    return text[:1].upper() + text[1:]
