def r_shake_then_say_not_today():
    """Two slower shakes, a short pause, then the words."""
    for i in range(2):
        pan_head(angle=0.4, speed=1.0)
        pan_head(angle=-0.4, speed=1.0)
    look_forward()
    wait(seconds=0.3)
    say(text="Sorry... not today.")
