def h_guard_dozing_wake_dark_glance_right():
    """Stand up, then turn the base to the right to check on them, and turn back."""
    stand(speed_scale=0.5)
    rotate(angle=-0.7, speed=0.6)
    wait(seconds=1.5)
    rotate(angle=0.7, speed=0.6)
