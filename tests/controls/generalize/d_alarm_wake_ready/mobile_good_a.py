def d_alarm_wake_ready():
    """Raise the head slowly, light up white, and announce being ready."""
    tilt_head(angle=0.0, speed=0.6)
    set_light(color="white", pattern="solid", brightness=0.8, duration=3.0)
    say(text="Good morning! I'm awake and ready for the day.")
