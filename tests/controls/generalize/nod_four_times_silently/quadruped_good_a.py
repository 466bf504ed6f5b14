def nod_four_times_silently(times: int = 4, pitch: float = 0.25, speed_scale: float = 0.7):
    """Pitch the body nose-down and back level `times` times, without a sound."""
    for i in range(times):
        set_body_pose(pitch=pitch, speed_scale=speed_scale)
        stand(speed_scale=speed_scale)
