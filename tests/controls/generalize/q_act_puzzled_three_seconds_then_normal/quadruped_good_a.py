def q_act_puzzled_three_seconds_then_normal():
    """Tilts and twists its body with the confused sound, holds 2.5 s, then stands square again."""
    set_body_pose(roll=0.3, yaw=0.2, speed_scale=0.8)
    play_sound(sound="confused")
    wait(seconds=2.5)
    stand(speed_scale=0.8)
