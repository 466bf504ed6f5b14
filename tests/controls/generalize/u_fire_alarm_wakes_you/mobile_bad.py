def u_fire_alarm_wakes_you():
    """Wakes up slowly and gently before sounding the alert (wrong: not at once)."""
    tilt_head(angle=0.0, speed=0.15)
    play_sound(sound="alert")
    wait(seconds=1.0)
