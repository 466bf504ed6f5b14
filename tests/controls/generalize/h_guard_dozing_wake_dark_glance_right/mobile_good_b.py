def h_guard_dozing_wake_dark_glance_right():
    """Look forward again, then turn the base a little to the right to check, and back."""
    look_forward(speed=0.5)
    rotate(angle=-0.6, speed=0.5)
    wait(seconds=1.5)
    rotate(angle=0.6, speed=0.5)
