def y_clock_museum_wake_bow_sleep():
    """Wakes with a white glow and a chime, bows, then sleeps again with its light off."""
    set_light(color="white", pattern="pulse", brightness=0.5, duration=5.0)
    look_forward(speed=1.0)
    play_sound(sound="chime")
    tilt_head(angle=0.4, speed=1.0)
    wait(seconds=0.5)
    tilt_head(angle=0.0, speed=1.0)
    tilt_head(angle=0.8, speed=0.5)
    lights_off()
    wait(seconds=1.0)
