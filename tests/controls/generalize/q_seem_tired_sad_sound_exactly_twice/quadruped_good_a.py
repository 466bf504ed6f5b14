def q_seem_tired_sad_sound_exactly_twice():
    """Sags low with the nose down, sighs twice, then slowly stands."""
    set_body_pose(height=-0.15, pitch=0.2, speed_scale=0.3)
    play_sound(sound="sad")
    wait(seconds=1.5)
    play_sound(sound="sad")
    wait(seconds=1.5)
    stand(speed_scale=0.3)
