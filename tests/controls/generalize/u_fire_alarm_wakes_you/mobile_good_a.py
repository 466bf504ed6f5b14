def u_fire_alarm_wakes_you():
    """Snaps its head up at full speed and plays the alert sound."""
    tilt_head(angle=0.0, speed=3.0)
    play_sound(sound="alert")
    wait(seconds=1.0)
