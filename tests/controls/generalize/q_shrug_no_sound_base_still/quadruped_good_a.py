def q_shrug_no_sound_base_still():
    """Raises the whole body, like hunching the shoulders, holds it, then settles back."""
    set_body_pose(height=0.1, pitch=-0.05, speed_scale=0.8)
    wait(seconds=0.5)
    stand(speed_scale=0.8)
