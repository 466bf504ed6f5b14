def i_announce_fire_drill_eleven():
    """Announces the drill at the wrong time (wrong: eleven o'clock)."""
    say(text="Attention please: the fire drill starts at ten o'clock.")
