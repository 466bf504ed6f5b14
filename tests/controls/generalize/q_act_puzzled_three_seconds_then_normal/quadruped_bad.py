def q_act_puzzled_three_seconds_then_normal():
    """Tilts and twists its body for three seconds and stays like that (wrong: it must go back to normal)."""
    set_body_pose(roll=0.3, yaw=0.2)
    play_sound(sound="confused")
    wait(seconds=3.0)
