def i_classroom_wake_dim_pink():
    """Wakes with the alert sound (wrong: it was to refrain from it)."""
    set_light(color="pink", brightness=0.3)
    play_sound(sound="alert")
    tilt_head(angle=0.0, speed=0.4)
    wait(seconds=1.0)
