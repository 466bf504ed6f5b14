def d_back_30cm_dont_turn_around():
    """Glance back over the shoulder with the head only, reverse slowly, then look ahead again."""
    pan_head(angle=2.0, speed=1.5)
    move_forward(distance=-0.15, speed=0.1)
    move_forward(distance=-0.15, speed=0.1)
    look_forward(speed=1.5)
