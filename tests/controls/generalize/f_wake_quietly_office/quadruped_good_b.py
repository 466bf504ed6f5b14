def f_wake_quietly_office():
    """Sit up first, then stand, with a dim light."""
    set_leds(color="white", brightness=0.3, duration=3.0)
    sit(speed_scale=0.5)
    wait(seconds=0.5)
    stand(speed_scale=0.5)
