def d_count_to_five_in_beeps(count: int = 5):
    """A beep with a small body bob for each number."""
    for i in range(count):
        play_sound(sound="beep")
        set_body_pose(height=-0.05, speed_scale=1.0)
        stand(speed_scale=1.0)
        wait(seconds=0.3)
