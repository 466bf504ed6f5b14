def b_alert_three_still(times: int = 3):
    """Three alerts, looking around with each (wrong: the head was to stay completely still)."""
    for i in range(times):
        play_sound(sound="alert")
        pan_head(angle=0.4, speed=1.5)
        pan_head(angle=-0.4, speed=1.5)
    look_forward(speed=1.5)
