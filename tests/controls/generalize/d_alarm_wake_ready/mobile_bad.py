def d_alarm_wake_ready():
    """Announce being ready (wrong: the head stays hanging down; it never wakes up)."""
    set_light(color="white", pattern="solid", brightness=0.8, duration=3.0)
    say(text="Good morning! I'm ready for the day.")
