def c_lie_five_seconds_get_up():
    """Lie down slowly with a dim light, stay five seconds, sit up, then stand."""
    set_leds(color="purple", pattern="solid", brightness=0.3, duration=5.0)
    lie_down(speed_scale=0.4)
    wait(seconds=5.0)
    sit(speed_scale=0.4)
    stand(speed_scale=0.4)
