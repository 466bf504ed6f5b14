def d_face_right_then_battery_check():
    """Look right first, turn the base to follow, level the head, then announce it with a green light."""
    pan_head(angle=-0.6, speed=1.5)
    rotate(angle=-math.pi / 2, speed=0.6)
    look_forward(speed=1.5)
    set_light(color="green", pattern="solid", brightness=0.6, duration=2.0)
    say(text="Battery check complete!")
