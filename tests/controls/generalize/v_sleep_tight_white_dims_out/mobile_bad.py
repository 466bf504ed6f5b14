def v_sleep_tight_white_dims_out():
    """Keeps the light at full brightness while speaking, then switches it off (no dimming)."""
    set_light(color="white", brightness=1.0)
    say(text="Sleep tight, see you in the morning")
    lights_off()
